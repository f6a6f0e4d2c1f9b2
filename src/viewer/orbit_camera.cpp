#include "viewer/orbit_camera.h"

#include "scene/camera_projection.h"

#include <algorithm>
#include <cmath>

namespace vkphong::viewer {
namespace {

// Any unit vector perpendicular to `n` (unit): only for an eye straight above the
// centre, where the horizontal direction the camera faces is undefined.
glm::vec3 anyPerpendicular(glm::vec3 n) {
    const glm::vec3 other = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(n, other));
}

bool finite(float a, float b = 0.0f) { return std::isfinite(a) && std::isfinite(b); }

}  // namespace

OrbitCamera::OrbitCamera(const scene::Camera& initial) : initial_(initial) {
    up_ = glm::normalize(initial.up);
    const glm::vec3 offset = initial.eye - initial.center;
    const float along = glm::dot(offset, up_);
    const glm::vec3 horizontal = offset - along * up_;
    const float across = glm::length(horizontal);
    front_ = across > 0.0f ? horizontal / across : anyPerpendicular(up_);
    side_ = glm::cross(up_, front_);  // front_ turned +90 degrees about up_
    // atan2 rather than asin: accurate near the poles, so reset() gives the eye back.
    initialState_ = State{initial.center, 0.0f, glm::degrees(std::atan2(along, across)), glm::length(offset)};
    reset();
}

void OrbitCamera::setBase(const scene::Camera& camera, const State& state) {
    base_ = camera;
    baseState_ = state;
    state_ = state;
    const float d = state.distance;
    minDistance_ = std::min(d, std::max(1e-3f, 0.01f * d));
    maxDistance_ = std::max(d, std::min(100.0f * d, 0.5f * camera.far));
    setHeight(camera.height);
}

void OrbitCamera::setHeight(float height) {
    base_.height = height;
    minHeight_ = 0.01f * height;
    maxHeight_ = 100.0f * height;
}

void OrbitCamera::toggleProjection() {
    if (orthographic()) {
        base_.projection = scene::Camera::Projection::Perspective;
        return;
    }
    setHeight(scene::viewHeightAtCenter(camera()));
    base_.projection = scene::Camera::Projection::Orthographic;
}

void OrbitCamera::reset() { setBase(initial_, initialState_); }

void OrbitCamera::frame(const scene::Camera& fitted) {
    setBase(fitted, State{fitted.center, state_.yaw, state_.pitch, glm::length(fitted.eye - fitted.center)});
}

void OrbitCamera::orbit(float dxPixels, float dyPixels) {
    if (!finite(dxPixels, dyPixels)) return;
    // Wrapped to [-180, 180] so long spins keep float precision.
    state_.yaw = std::remainder(state_.yaw + dxPixels * kDegreesPerPixel, 360.0f);
    state_.pitch = std::clamp(state_.pitch - dyPixels * kDegreesPerPixel, -kMaxPitchDegrees, kMaxPitchDegrees);
}

void OrbitCamera::pan(float dxPixels, float dyPixels, float viewportHeightPixels) {
    if (!finite(dxPixels, dyPixels) || !(viewportHeightPixels > 0.0f)) return;
    // The height of the view at the centre's depth, spread over the viewport's rows.
    const float worldPerPixel = scene::viewHeightAtCenter(camera()) / viewportHeightPixels;
    const glm::vec3 s = right();
    const glm::vec3 u = glm::cross(direction(), s);  // the view's up, as lookAt computes it
    // The scene follows the cursor, so the camera moves the opposite way; y is down.
    state_.center += (-dxPixels * s + dyPixels * u) * worldPerPixel;
}

void OrbitCamera::dolly(float steps) {
    if (!finite(steps)) return;
    const float scale = std::pow(kDollyPerStep, steps);
    if (orthographic()) base_.height = std::clamp(base_.height * scale, minHeight_, maxHeight_);
    else state_.distance = std::clamp(state_.distance * scale, minDistance_, maxDistance_);
}

scene::Camera OrbitCamera::camera() const {
    scene::Camera c = base_;
    if (state_ != baseState_) {
        c.center = state_.center;
        c.eye = state_.center + state_.distance * direction();
    }
    return c;
}

glm::vec3 OrbitCamera::direction() const {
    const float yaw = glm::radians(state_.yaw), pitch = glm::radians(state_.pitch);
    const glm::vec3 horizontal = std::cos(yaw) * front_ + std::sin(yaw) * side_;
    return std::cos(pitch) * horizontal + std::sin(pitch) * up_;
}

// normalize(cross(center - eye, up)) written out: a unit vector even at any pitch.
glm::vec3 OrbitCamera::right() const {
    const float yaw = glm::radians(state_.yaw);
    return std::cos(yaw) * side_ - std::sin(yaw) * front_;
}

}  // namespace vkphong::viewer
