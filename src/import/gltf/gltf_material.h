// glTF's metallic-roughness materials as Phong materials (docs/scene_format.md,
// "Imported materials").
#pragma once

#include "default_material.h"
#include "scene/scene.h"

#include <tiny_gltf.h>

#include <string>

namespace vkphong::import {

// kd = base * (1 - metallic / 2), ka = kd, ks = mix(0.04, base, metallic),
// shininess = 2 / alpha^2 - 2 with alpha = roughness^2 (at most kMaxShininess),
// ke = emissiveFactor * emissiveStrength, clamped to 1. `base` is baseColorFactor's RGB.
scene::Material phongFromGltf(const tinygltf::Material& m, std::string name);

// emissiveFactor * KHR_materials_emissive_strength, unclamped: the ke of a material with
// an emissiveTexture, whose texels it scales (without one, a ke past 1 shows as 1 anyway).
glm::vec3 emissiveOf(const tinygltf::Material& m);

}  // namespace vkphong::import
