// The scene file's "camera" (internal to the loader): gluLookAt's eye, center and up; or
// "fit": true, placed to frame what the tree draws; or "gltf": N, an imported model's
// camera. The last two are read once the tree is.
#pragma once

#include "json_reader.h"
#include "scene/scene.h"

namespace vkphong::scenefile {

// Whether the camera is "fit" or "gltf", read with readPlacedCamera after the tree.
bool placedAfterTree(const Reader& r);

scene::Camera readLookAtCamera(const Reader& r);

// `scene` has its tree; the parameters' values in the file place the camera.
scene::Camera readPlacedCamera(const Reader& r, const scene::Scene& scene);

}  // namespace vkphong::scenefile
