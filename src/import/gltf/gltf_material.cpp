// Why these formulas: the glTF specification's BRDF takes its diffuse colour from the
// base colour, (1 - metallic) of it, and its specular F0 as mix(0.04, base, metallic).
// A metal's look comes from the environment it reflects, which vkphong's directional
// lights do not provide: with kd = 0 a metal would render black but for highlights, so
// half its base colour stays diffuse as a stand-in for that reflected light. Blinn-Phong
// with n = 2 / alpha^2 - 2 has the same peak width as the Beckmann distribution for
// alpha (Walter et al. 2007), and glTF's alpha is roughness squared.
#include "gltf/gltf_material.h"

#include <algorithm>
#include <cmath>

namespace vkphong::import {
namespace {

float shininessFor(double roughness) {
    const double alpha = roughness * roughness;
    if (alpha <= 0.0) return kMaxShininess;
    return static_cast<float>(std::clamp(2.0 / (alpha * alpha) - 2.0, 0.0, double(kMaxShininess)));
}

float emissiveStrength(const tinygltf::Material& m) {
    const auto it = m.extensions.find("KHR_materials_emissive_strength");
    if (it == m.extensions.end() || !it->second.Has("emissiveStrength")) return 1.0f;
    return static_cast<float>(it->second.Get("emissiveStrength").GetNumberAsDouble());
}

glm::vec3 rgb(const std::vector<double>& v, glm::vec3 fallback) {
    if (v.size() < 3) return fallback;
    return glm::clamp(glm::vec3(float(v[0]), float(v[1]), float(v[2])), 0.0f, 1.0f);
}

}  // namespace

glm::vec3 emissiveOf(const tinygltf::Material& m) { return rgb(m.emissiveFactor, glm::vec3(0.0f)) * emissiveStrength(m); }

scene::Material phongFromGltf(const tinygltf::Material& m, std::string name) {
    const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
    const glm::vec3 base = rgb(pbr.baseColorFactor, glm::vec3(1.0f));
    const auto metallic = static_cast<float>(std::clamp(pbr.metallicFactor, 0.0, 1.0));
    scene::Material out;
    out.name = std::move(name);
    out.kd = base * (1.0f - 0.5f * metallic);
    out.ka = out.kd;
    out.kaFollowsKd = true;  // a texture or vertex colour then modulates both
    out.ks = glm::mix(glm::vec3(0.04f), base, metallic);
    out.shininess = shininessFor(std::clamp(pbr.roughnessFactor, 0.0, 1.0));
    out.ke = glm::min(emissiveOf(m), glm::vec3(1.0f));
    return out;
}

}  // namespace vkphong::import
