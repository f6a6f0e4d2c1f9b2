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

// Key k's value, component j (CubicSpline keys hold in-tangent, value, out-tangent).
float keyValue(const Channel& c, std::size_t k, std::uint32_t j) {
    const bool cubic = c.interpolation == Channel::Interpolation::CubicSpline;
    return c.values[k * c.width * (cubic ? 3 : 1) + (cubic ? c.width : 0) + j];
}

std::vector<float> keyValues(const Channel& c, std::size_t k) {
    std::vector<float> v(c.width);
    for (std::uint32_t j = 0; j < c.width; ++j) v[j] = keyValue(c, k, j);
    return v;
}

std::vector<float> normalised(std::vector<float> v) {
    float length2 = 0.0f;
    for (const float x : v) length2 += x * x;
    if (length2 > 0.0f) {
        for (float& x : v) x /= std::sqrt(length2);
    }
    return v;
}

// Slerp from a to b (unit quaternions as 4 floats) by s on the shorter arc; nearly
// equal keys fall back to a normalised straight line, where sin(angle) loses precision.
std::vector<float> slerp(const std::vector<float>& a, std::vector<float> b, float s) {
    float d = 0.0f;
    for (std::size_t j = 0; j < 4; ++j) d += a[j] * b[j];
    if (d < 0.0f) {
        for (float& x : b) x = -x;
        d = -d;
    }
    std::vector<float> out(4);
    if (d > 0.9995f) {
        for (std::size_t j = 0; j < 4; ++j) out[j] = a[j] + s * (b[j] - a[j]);
        return normalised(out);
    }
    const float angle = std::acos(std::min(d, 1.0f)), sine = std::sin(angle);
    const float wa = std::sin((1.0f - s) * angle) / sine, wb = std::sin(s * angle) / sine;
    for (std::size_t j = 0; j < 4; ++j) out[j] = wa * a[j] + wb * b[j];
    return out;
}

std::vector<float> cubicSpline(const Channel& c, std::size_t k, float s, float h) {
    const float s2 = s * s, s3 = s2 * s;
    const std::size_t stride = 3 * c.width;
    std::vector<float> out(c.width);
    for (std::uint32_t j = 0; j < c.width; ++j) {
        const float v0 = keyValue(c, k, j), v1 = keyValue(c, k + 1, j);
        const float b0 = c.values[k * stride + 2 * c.width + j];  // out-tangent of key k
        const float a1 = c.values[(k + 1) * stride + j];          // in-tangent of key k + 1
        out[j] = (2 * s3 - 3 * s2 + 1) * v0 + (s3 - 2 * s2 + s) * h * b0 + (-2 * s3 + 3 * s2) * v1 + (s3 - s2) * h * a1;
    }
    return c.rotation ? normalised(out) : out;
}

}  // namespace

std::vector<float> channelValue(const Channel& c, float t) {
    const std::vector<float>& times = c.times;
    if (t <= times.front()) return keyValues(c, 0);
    if (t >= times.back()) return keyValues(c, times.size() - 1);
    const auto next = std::upper_bound(times.begin(), times.end(), t);
    const auto k = std::size_t(next - times.begin()) - 1;
    const float h = times[k + 1] - times[k], s = (t - times[k]) / h;
    switch (c.interpolation) {
    case Channel::Interpolation::Step: return keyValues(c, k);
    case Channel::Interpolation::CubicSpline: return cubicSpline(c, k, s, h);
    case Channel::Interpolation::Linear: break;
    }
    const std::vector<float> a = keyValues(c, k), b = keyValues(c, k + 1);
    if (c.rotation) return slerp(a, b, s);
    std::vector<float> out(c.width);
    for (std::uint32_t j = 0; j < c.width; ++j) out[j] = a[j] + s * (b[j] - a[j]);
    return out;
}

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
    const auto& a = *scene.animation;
    return std::any_of(a.tracks.begin(), a.tracks.end(), [&](const Track& t) { return t.parameter == index; }) ||
           std::any_of(a.channels.begin(), a.channels.end(),
                       [&](const Channel& c) { return index >= c.parameter && index < c.parameter + c.width; });
}

}  // namespace vkphong::scene
