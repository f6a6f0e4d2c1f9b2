// What every importer shares about materials: the material of a primitive or model that
// names none, and the highest shininess an imported material gets. Plain scene data, so
// the OBJ importer needs no glTF parser to include it.
#pragma once

#include "scene/scene.h"

namespace vkphong::import {

// A smooth roughness gives an infinite Blinn-Phong exponent; past this the highlight is
// smaller than a pixel anyway.
inline constexpr float kMaxShininess = 1000.0f;

// Light grey plastic: kd = ka = 0.8, ks = 0.04, shininess 30 (roughness 0.5).
scene::Material defaultModelMaterial();

}  // namespace vkphong::import
