// A material's texture reference that names no texture (glTF's textureInfo without a
// valid "index": assimp's wrongTypes/badNumber.gltf and badUint.gltf) is taken out of
// the document before it is checked and read, with one warning, so the material draws
// without that map, as f3d and assimp draw it, instead of the whole file being refused.
#pragma once

#include "import/json_parse.h"

#include <string>
#include <vector>

namespace vkphong::import {

// Removes every such reference from `document`'s materials; returns one warning each,
// "FILE: materials[0].normalTexture: what: ignored (drawn without this map)".
std::vector<std::string> dropUnnamedTextures(Json& document, const std::string& file);

}  // namespace vkphong::import
