#include "scene/animation.h"

#include "scene/pose.h"

#include <algorithm>
#include <cmath>

namespace vkphong::scene {
namespace {

// The tangent at key i of a Catmull-Rom spline through uneven times.
float tangent(const std::vector<glm::vec2>& k, std::size_t i) {
    const std::size_t before = i == 0 ? 0 : i - 1, after = std::min(i + 1, k.size() - 1);
    if (before == after) return 0.0f;
    return (k[after].y - k[before].y) / (k[after].x - k[before].x);
}

float hermite(float p0, float m0, float p1, float m1, float s, float h) {
    const float s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * h * m0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * h * m1;
}

}  // namespace

float trackValue(const Track& track, float t) {
    const std::vector<glm::vec2>& k = track.keys;
    if (t <= k.front().x) return k.front().y;
    if (t >= k.back().x) return k.back().y;
    // The segment [k[i], k[i+1]) holding t.
    const auto next = std::upper_bound(k.begin(), k.end(), t, [](float x, const glm::vec2& key) { return x < key.x; });
    const auto i = std::size_t(next - k.begin()) - 1;
    const float h = k[i + 1].x - k[i].x, s = (t - k[i].x) / h;
    switch (track.interpolation) {
    case Track::Interpolation::Step: return k[i].y;
    case Track::Interpolation::Linear: return k[i].y + s * (k[i + 1].y - k[i].y);
    case Track::Interpolation::Cubic: return hermite(k[i].y, tangent(k, i), k[i + 1].y, tangent(k, i + 1), s, h);
    }
    return k[i].y;
}

float animationTime(const Animation& animation, float t) {
    if (!animation.loop || !(animation.duration > 0.0f)) return t;
    const float wrapped = std::fmod(t, animation.duration);
    return wrapped < 0.0f ? wrapped + animation.duration : wrapped;
}

void applyAnimation(Scene& scene, float t) {
    Pose pose = filePose(scene);
    applyAnimation(scene, t, pose);
    for (std::size_t i = 0; i < scene.parameters.size(); ++i) scene.parameters[i].value = pose.parameters[i];
}

bool isAnimated(const Scene& scene, std::size_t index) {
    if (!scene.animation) return false;
    return std::any_of(scene.animation->tracks.begin(), scene.animation->tracks.end(),
                       [&](const Track& t) { return t.parameter == index; });
}

}  // namespace vkphong::scene
