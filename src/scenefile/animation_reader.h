// The scene file's "animation" (internal to the loader): duration, loop and one track
// per parameter, checked strictly like the rest of the file.
#pragma once

#include "json_reader.h"

namespace vkphong::scenefile {

// `parameters`: the scene's, already read, which tracks name.
scene::Animation readAnimation(const Reader& r, const std::vector<scene::Parameter>& parameters);

}  // namespace vkphong::scenefile
