// The scene file's "animation" (internal to the loader): duration, loop and one track
// per parameter, checked strictly like the rest of the file.
#pragma once

#include "json_reader.h"

namespace vkphong::scene {

// `parameters`: the scene's, already read, which tracks name.
Animation readAnimation(const Reader& r, const std::vector<Parameter>& parameters);

}  // namespace vkphong::scene
