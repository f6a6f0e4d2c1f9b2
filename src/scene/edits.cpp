#include "edits.h"

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

namespace vkphong::scene {
namespace {

glm::vec3 unitColour(glm::vec3 c) { return glm::clamp(c, glm::vec3(0.0f), glm::vec3(1.0f)); }

// Intensities are finite and non-negative, and may exceed 1 (SCENE_FORMAT.md).
glm::vec3 intensity(glm::vec3 c) {
    for (int i = 0; i < 3; ++i) c[i] = std::isfinite(c[i]) ? std::max(c[i], 0.0f) : 0.0f;
    return c;
}

template <typename T>
bool assign(T& to, const T& value) {
    if (to == value) return false;
    to = value;
    return true;
}

}  // namespace

bool setAmbient(Scene& scene, glm::vec3 la) { return assign(scene.ambient, intensity(la)); }

bool setLight(Scene& scene, std::size_t index, const Light& light) {
    if (index >= scene.lights.size()) return false;
    Light checked = scene.lights[index];
    if (glm::length(light.toLight) > 1e-4f) checked.toLight = glm::normalize(light.toLight);
    checked.intensity = intensity(light.intensity);
    const bool changed = checked.toLight != scene.lights[index].toLight || checked.intensity != scene.lights[index].intensity;
    scene.lights[index] = checked;
    return changed;
}

bool setMaterial(Scene& scene, std::size_t index, const Material& material) {
    if (index >= scene.materials.size()) return false;
    Material& m = scene.materials[index];
    bool changed = assign(m.ke, unitColour(material.ke));
    changed |= assign(m.ka, unitColour(material.ka));
    changed |= assign(m.kd, unitColour(material.kd));
    changed |= assign(m.ks, unitColour(material.ks));
    changed |= assign(m.shininess, std::max(material.shininess, 0.0f));
    return changed;
}

}  // namespace vkphong::scene
