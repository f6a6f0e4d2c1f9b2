#include "viewer/instrument_colors.h"

#include <algorithm>
#include <cmath>

namespace vkphong::viewer {

glm::ivec3 idColor(std::uint32_t index) {
    std::uint32_t h = (index + 1u) * 0x9E3779B1u;  // unsigned: wraps as in GLSL
    h ^= h >> 16;
    h *= 0x85EBCA6Bu;
    h ^= h >> 13;
    const auto channel = [](std::uint32_t byte) { return int(55u + byte % 201u); };
    return {channel(h & 255u), channel((h >> 8) & 255u), channel((h >> 16) & 255u)};
}

int depthGrey(std::optional<float> z, const DepthRange& range) {
    if (!z || !std::isfinite(*z)) return 0;
    const float t = std::clamp((*z - range.near) / (range.far - range.near), 0.0f, 1.0f);
    return int(std::floor(255.0f * (1.0f - t) + 0.5f));
}

DepthRange depthRange(std::optional<float> distance, float radius, float near, float far) {
    if (!distance) return {near, far};
    const float from = std::max(near, *distance - radius), to = std::min(far, *distance + radius);
    if (to <= from) return {near, far};  // wholly behind the eye or beyond far
    return {from, to};
}

}  // namespace vkphong::viewer
