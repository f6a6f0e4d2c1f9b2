#include "gltf/gltf_lights.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vkphong::import {

float spotExponent(double inner, double outer) {
    const double m = 0.5 * (inner + outer);
    const double t = (std::cos(m) - std::cos(outer)) / (std::cos(inner) - std::cos(outer));
    const double logCos = std::log(std::cos(m));
    if (!(t > 0.0) || !(logCos < 0.0)) return 0.0f;  // a cone of zero width: no falloff to match
    return static_cast<float>(std::clamp(2.0 * std::log(t) / logCos, 0.0, 128.0));
}

scene::Light lightFromGltf(const tinygltf::Light& light) {
    scene::Light out;
    const glm::vec3 color = light.color.size() == 3
                                ? glm::vec3(float(light.color[0]), float(light.color[1]), float(light.color[2]))
                                : glm::vec3(1.0f);
    out.intensity = color * static_cast<float>(light.intensity / std::numbers::pi);
    if (light.type == "directional") {
        out.type = scene::Light::Type::Directional;
        out.toLight = {0.0f, 0.0f, 1.0f};  // it shines down -z: towards it is +z
        return out;
    }
    out.type = light.type == "spot" ? scene::Light::Type::Spot : scene::Light::Type::Point;
    out.position = glm::vec3(0.0f);
    out.attenuation = {0.0f, 0.0f, 1.0f};
    if (out.type == scene::Light::Type::Spot) {
        out.direction = {0.0f, 0.0f, -1.0f};
        out.cutoff = std::min(static_cast<float>(light.spot.outerConeAngle * 180.0 / std::numbers::pi), 90.0f);
        out.exponent = spotExponent(light.spot.innerConeAngle, light.spot.outerConeAngle);
    }
    return out;
}

std::optional<std::size_t> nodeLightIndex(const tinygltf::Node& node) {
    const auto ext = node.extensions.find("KHR_lights_punctual");
    if (ext == node.extensions.end() || !ext->second.Has("light")) return std::nullopt;
    return static_cast<std::size_t>(ext->second.Get("light").GetNumberAsInt());
}

}  // namespace vkphong::import
