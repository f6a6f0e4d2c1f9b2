// Edits to a loaded scene's lighting and materials, kept within what the loader accepts
// from a file: colours in [0, 1], intensities finite and >= 0 (above 1 too), a light's
// direction a unit vector (a zero one is not taken), shininess >= 0. The viewer's panel goes through these as its sliders go
// through Controls::setParameter. Each returns whether the scene changed.
#pragma once

#include "scene.h"

#include <cstddef>

namespace vkphong::scene {

bool setAmbient(Scene& scene, glm::vec3 la);
bool setLight(Scene& scene, std::size_t index, const Light& light);
bool setMaterial(Scene& scene, std::size_t index, const Material& material);

}  // namespace vkphong::scene
