// A model's glTF camera as the scene camera: "camera": {"gltf": N} in a scene file
// (camera_reader.cpp) and --gltf-camera N on the command line (app/camera_options.cpp).
#pragma once

#include "scene/camera_fit.h"
#include "scene/scene.h"

#include <cstddef>
#include <span>

namespace vkphong::scene {

// Camera `index` of scene.modelCameras, placed by the world matrix of its node at the
// parameter values `values`: the eye at the node's origin looking down its -z, +y up;
// `yfov` as fovy (an orthographic camera: height 2 ymag); znear and zfar, or with an
// infinite zfar a far plane that encloses `drawn` (what is drawn). The centre, about
// which the viewer orbits, lies at the depth of drawn's centre. Throws
// std::invalid_argument saying what is wrong: no model, an index out of range, a camera
// that no node carries.
Camera modelCamera(const Scene& scene, std::size_t index, std::span<const float> values, const BoundingSphere& drawn);

}  // namespace vkphong::scene
