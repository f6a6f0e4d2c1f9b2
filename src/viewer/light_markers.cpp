#include "light_markers.h"

#include <cmath>
#include <numbers>

namespace vkphong::viewer {
namespace {

using Type = scene::Light::Type;

glm::vec2 toPixels(const MarkerView& view, const glm::vec4& clip) {
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return (ndc + 1.0f) * 0.5f * view.extent;
}

glm::vec4 toClip(const MarkerView& view, glm::vec3 world) {
    return view.projection * view.view * glm::vec4(world, 1.0f);
}

// Two unit vectors completing `d` (unit) to an orthonormal basis.
std::pair<glm::vec3, glm::vec3> basisAround(glm::vec3 d) {
    const glm::vec3 helper = std::abs(d.x) < 0.9f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
    const glm::vec3 u = glm::normalize(glm::cross(d, helper));
    return {u, glm::cross(d, u)};
}

void addCone(const scene::Light& spot, std::size_t i, const MarkerView& view, LightMarkers& out) {
    const std::vector<glm::vec3> rim = coneRim(spot, view.length);
    for (std::size_t k = 0; k < rim.size(); ++k) {
        if (auto side = projectSegment(view, spot.position, rim[k], i)) out.lines.push_back(*side);
        if (auto edge = projectSegment(view, rim[k], rim[(k + 1) % rim.size()], i)) out.lines.push_back(*edge);
    }
    if (rim.empty()) {  // no cone: a short line along the direction shows where it points
        if (auto axis = projectSegment(view, spot.position, spot.position + 0.5f * view.length * spot.direction, i))
            out.lines.push_back(*axis);
    }
}

// The shaft from where the light comes from towards the centre, and a head drawn on
// screen (so it is seen whatever the arrow's direction in 3D).
void addArrow(const scene::Light& light, std::size_t i, const MarkerView& view, LightMarkers& out) {
    const glm::vec3 tail = view.sceneCentre + 1.5f * view.length * light.toLight;
    const glm::vec3 tip = view.sceneCentre + 0.5f * view.length * light.toLight;
    const std::optional<MarkerLine> shaft = projectSegment(view, tail, tip, i);
    if (!shaft) return;
    out.lines.push_back(*shaft);
    if (auto source = projectPoint(view, tail)) out.dots.push_back({*source, i});
    const glm::vec2 along = shaft->to - shaft->from;
    const float length = glm::length(along);
    if (length < 1.0f) return;  // seen end on: the dot is all there is
    const glm::vec2 back = -along / length * std::min(12.0f, 0.4f * length);
    const glm::vec2 side(-back.y * 0.5f, back.x * 0.5f);
    out.lines.push_back({shaft->to, shaft->to + back + side, i});
    out.lines.push_back({shaft->to, shaft->to + back - side, i});
}

}  // namespace

MarkerView markerViewFor(const glm::mat4& view, const glm::mat4& projection, glm::vec2 extent,
                         const scene::Camera& camera) {
    return {view, projection, extent, camera.center, 0.25f * glm::distance(camera.eye, camera.center)};
}

std::optional<glm::vec2> projectPoint(const MarkerView& view, glm::vec3 world) {
    const glm::vec4 clip = toClip(view, world);
    if (clip.z < 0.0f || clip.w <= 0.0f) return std::nullopt;
    return toPixels(view, clip);
}

std::optional<MarkerLine> projectSegment(const MarkerView& view, glm::vec3 a, glm::vec3 b, std::size_t light) {
    glm::vec4 ca = toClip(view, a), cb = toClip(view, b);
    if (ca.z < 0.0f && cb.z < 0.0f) return std::nullopt;
    // Cut at clip z = 0 (the near plane), where w > 0 for both projections.
    if (ca.z < 0.0f) ca = glm::mix(ca, cb, ca.z / (ca.z - cb.z));
    if (cb.z < 0.0f) cb = glm::mix(cb, ca, cb.z / (cb.z - ca.z));
    if (ca.w <= 0.0f || cb.w <= 0.0f) return std::nullopt;
    return MarkerLine{toPixels(view, ca), toPixels(view, cb), light};
}

std::vector<glm::vec3> coneRim(const scene::Light& spot, float length) {
    if (spot.cutoff == scene::kNoCone) return {};
    const auto [u, w] = basisAround(spot.direction);
    const float angle = glm::radians(spot.cutoff);
    std::vector<glm::vec3> rim;
    for (int k = 0; k < kConeSides; ++k) {
        const float phi = 2.0f * std::numbers::pi_v<float> * float(k) / float(kConeSides);
        const glm::vec3 out = std::cos(phi) * u + std::sin(phi) * w;
        rim.push_back(spot.position + length * (std::cos(angle) * spot.direction + std::sin(angle) * out));
    }
    return rim;
}

LightMarkers lightMarkers(std::span<const scene::Light> lights, const MarkerView& view) {
    LightMarkers out;
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const scene::Light& light = lights[i];
        if (light.type == Type::Directional) {
            addArrow(light, i, view, out);
            continue;
        }
        if (auto at = projectPoint(view, light.position)) out.dots.push_back({*at, i});
        if (light.type == Type::Spot) addCone(light, i, view, out);
    }
    return out;
}

}  // namespace vkphong::viewer
