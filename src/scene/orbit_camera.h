// The viewer's camera controller, plain code so it is tested on synthetic drags: a
// turntable around Camera::center. Yaw turns about the scene camera's up vector,
// pitch tilts towards it, clamped short of the poles so the view never flips.
// Window coordinates: pixels, x right, y down.
#pragma once

#include "scene.h"

#include <glm/glm.hpp>

namespace vkphong::scene {

class OrbitCamera {
public:
    static constexpr float kDegreesPerPixel = 0.25f;  // orbit: a drag of D px turns D/4 degrees
    static constexpr float kMaxPitchDegrees = 89.0f;  // from the plane perpendicular to up
    static constexpr float kDollyPerStep = 0.9f;      // scroll: distance *= 0.9 per step in

    // Expects a camera loadScene accepts: eye != center, up not parallel to the view.
    // Its pitch is kept as is, even beyond the limit, until the first orbit.
    explicit OrbitCamera(const Camera& initial);

    // Moves the eye with the cursor: drag right turns the eye right around the centre
    // (yaw += dx/4 degrees, the scene appears to turn left); drag up (dy < 0) raises
    // the eye (pitch -= dy/4 degrees). Pitch is clamped to +-kMaxPitchDegrees.
    void orbit(float dxPixels, float dyPixels);

    // Moves centre and eye together in the view plane so that the point at the
    // centre's depth stays under the cursor. No-op for a non-positive height.
    void pan(float dxPixels, float dyPixels, float viewportHeightPixels);

    // steps > 0 moves in: distance *= kDollyPerStep^steps, clamped to
    // [minDistance(), maxDistance()], so the eye never reaches the centre.
    void dolly(float steps);

    void reset();  // back to the initial camera

    Camera camera() const;  // eye from the state; center, up, fovy, near, far as given
    float yawDegrees() const { return yaw_; }
    float pitchDegrees() const { return pitch_; }
    float distance() const { return distance_; }
    glm::vec3 center() const { return center_; }

    // max(1e-3, 1% of the initial distance), never above the initial distance.
    float minDistance() const { return minDistance_; }
    // 100x the initial distance or half the far plane, whichever is nearer, never
    // below the initial distance: further out the model would be cut by the far plane.
    float maxDistance() const { return maxDistance_; }

private:
    glm::vec3 direction() const;  // unit vector from the centre to the eye
    glm::vec3 right() const;      // the view's right vector, as lookAt computes it

    Camera initial_;
    glm::vec3 up_{0.0f}, front_{0.0f}, side_{0.0f};  // the turntable basis: yaw 0 faces front_
    float initialPitch_ = 0.0f, initialDistance_ = 0.0f;
    float minDistance_ = 0.0f, maxDistance_ = 0.0f;
    glm::vec3 center_{0.0f};
    float yaw_ = 0.0f, pitch_ = 0.0f, distance_ = 0.0f;
};

}  // namespace vkphong::scene
