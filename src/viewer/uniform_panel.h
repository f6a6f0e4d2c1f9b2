// The panel's "uniforms" section (docs/shaders.md, "User uniforms"): a control per member
// of the shaders' Params block, from its comment's range: a slider for a float or an int,
// one per component for a vector, a colour picker for a vec3/vec4 whose name holds
// "color" or "colour". A member the compiler optimised away is listed as such instead of
// a slider that would do nothing.
#pragma once

#include "glsl/user_values.h"

namespace vkphong::viewer {

// Inside the panel's window: draws the section if the shaders declare members.
void uniformControls(glsl::UserValues& values);

}  // namespace vkphong::viewer
