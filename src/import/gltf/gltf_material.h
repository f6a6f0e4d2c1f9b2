// glTF's metallic-roughness materials as Phong materials (docs/scene_format.md,
// "Imported materials"), and the material of a primitive or model that names none.
#pragma once

#include "scene/scene.h"

#include <tiny_gltf.h>

#include <string>

namespace vkphong::scene {

// kd = base * (1 - metallic / 2), ka = kd, ks = mix(0.04, base, metallic),
// shininess = 2 / alpha^2 - 2 with alpha = roughness^2 (at most kMaxShininess),
// ke = emissiveFactor * emissiveStrength, clamped to 1. `base` is baseColorFactor's RGB.
Material phongFromGltf(const tinygltf::Material& m, std::string name);

// A smooth roughness gives an infinite Blinn-Phong exponent; past this the highlight is
// smaller than a pixel anyway.
inline constexpr float kMaxShininess = 1000.0f;

// Light grey plastic: kd = ka = 0.8, ks = 0.04, shininess 30 (roughness 0.5).
Material defaultModelMaterial();

}  // namespace vkphong::scene
