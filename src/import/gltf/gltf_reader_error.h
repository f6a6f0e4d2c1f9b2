// tinygltf's refusal of a file the own check (gltf_check.h) passed, in vkphong's words
// (internal to the scene library): the check is meant to leave tinygltf nothing to
// refuse, and this is the net below it, so that its text never reaches the user as is.
#pragma once

#include "import/json_parse.h"

#include <string>

namespace vkphong::import {

// "FILE: PATH: what" for tinygltf's first message `err` about `document`: a property
// missing ("'byteLength' property is missing in BufferView.") or of the wrong type
// ("'name' property is not a string type.") at the first place in the document that
// shows it, an image's by its index; anything else "FILE: not valid glTF 2.0 (what)",
// what cut to 80 characters.
std::string readerError(const std::string& err, const Json& document, const std::string& file);

}  // namespace vkphong::import
