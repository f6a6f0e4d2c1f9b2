// --eye, --center, --up, --fovy, --ortho and --fit: the scene camera's fields replaced
// from the command line (docs/cli.md, "Additions"), checked as the loader checks a scene's
// camera, and the camera fitted to what is drawn.
#pragma once

#include "capture/field_text.h"
#include "capture/render_options.h"

#include "scene/pose.h"
#include "scene/scene.h"

#include <glm/vec3.hpp>
#include <string>

namespace vkphong::capture {

// "X,Y,Z" as three finite numbers (each may begin with a minus sign); UsageError naming
// `field` otherwise.
glm::vec3 parseVector(Field field, const std::string& text);

// Replaces the camera fields the options give (--ortho H: orthographic, H high);
// UsageError when the result is not a camera (eye at the centre, up parallel to the view,
// fovy outside (0, 180), a height not above 0) or --fovy sizes an orthographic view.
void applyCameraOptions(const RenderOptions& options, scene::Camera& camera);

// The camera a command renders with, into pose.camera from the pose's (the scene's, its
// parameters already set): the model's glTF camera with --gltf-camera N (UsageError if it
// has none such), or a fitted scene camera fitted again at the image's aspect; then the
// overrides, then --fit from the direction they leave (eye towards centre). Without --fit,
// a model file's near and far enclose the model as seen from the final eye, so an
// override cannot cut it off.
void placeCamera(const RenderOptions& options, const scene::Scene& scene, scene::Pose& pose);

}  // namespace vkphong::capture
