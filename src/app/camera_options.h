// --eye, --center, --up and --fovy: the scene camera's fields replaced from the command
// line (CLI.md, "Additions"), checked as the loader checks a scene's camera.
#pragma once

#include "render_options.h"

#include "scene/scene.h"

#include <glm/vec3.hpp>
#include <string>

namespace vkphong::app {

// "X,Y,Z" as three finite numbers (each may begin with a minus sign); UsageError naming
// `option` otherwise.
glm::vec3 parseVector(const std::string& option, const std::string& text);

// Replaces the camera fields the options give; UsageError when the result is not a
// camera (eye at the centre, up parallel to the view, fovy outside (0, 180)).
void applyCameraOptions(const RenderOptions& options, scene::Camera& camera);

}  // namespace vkphong::app
