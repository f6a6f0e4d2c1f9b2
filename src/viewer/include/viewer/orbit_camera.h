// The viewer's camera controller, plain code so it is tested on synthetic drags: a
// turntable around Camera::center. Yaw turns about the scene camera's up vector,
// pitch tilts towards it, clamped short of the poles so the view never flips. In an
// orthographic view the eye's distance shows nothing, so dolly scales the view's height.
// Window coordinates: pixels, x right, y down.
#pragma once

#include "scene/scene.h"

#include <glm/glm.hpp>

namespace vkphong::viewer {

class OrbitCamera {
public:
    static constexpr float kDegreesPerPixel = 0.25f;  // orbit: a drag of D px turns D/4 degrees
    static constexpr float kMaxPitchDegrees = 89.0f;  // from the plane perpendicular to up
    static constexpr float kDollyPerStep = 0.9f;      // scroll: distance (or height) *= 0.9 per step in

    // Expects a camera loadScene accepts: eye != center, up not parallel to the view.
    // Its pitch is kept as is, even beyond the limit, until the first orbit.
    explicit OrbitCamera(const scene::Camera& initial);

    // Moves the eye with the cursor: drag right turns the eye right around the centre
    // (yaw += dx/4 degrees, the scene appears to turn left); drag up (dy < 0) raises
    // the eye (pitch -= dy/4 degrees). Pitch is clamped to +-kMaxPitchDegrees.
    void orbit(float dxPixels, float dyPixels);

    // Moves centre and eye together in the view plane so that the point at the
    // centre's depth stays under the cursor. No-op for a non-positive height.
    void pan(float dxPixels, float dyPixels, float viewportHeightPixels);

    // steps > 0 moves in: distance *= kDollyPerStep^steps, clamped to
    // [minDistance(), maxDistance()], so the eye never reaches the centre. Orthographic:
    // the height instead, clamped to [minHeight(), maxHeight()]; the eye stays.
    void dolly(float steps);

    // Perspective to orthographic and back, the eye where it is. To orthographic the
    // height becomes the perspective view's height at the centre, 2 distance tan(fovy/2),
    // so what lies at the centre's depth keeps its size on screen.
    void toggleProjection();

    // The viewer's "frame all": the camera moved to `fitted`, a camera looking the way
    // this one looks now (camera_fit.h's fitCamera of camera()), taking its centre,
    // distance, near and far; yaw and pitch stay. camera() is `fitted` itself until the
    // next move, and the dolly limits follow the new distance and far plane as they
    // followed the initial ones.
    void frame(const scene::Camera& fitted);

    void reset();  // back to the initial camera, its projection, near, far and dolly limits

    // Eye from the state, projection and height as dolly and toggleProjection leave them;
    // up, fovy, near, far as given (or framed).
    scene::Camera camera() const;
    float yawDegrees() const { return state_.yaw; }
    float pitchDegrees() const { return state_.pitch; }
    float distance() const { return state_.distance; }
    glm::vec3 center() const { return state_.center; }

    // The base camera is the initial one, or the last one framed.
    // max(1e-3, 1% of the base distance), never above the base distance.
    float minDistance() const { return minDistance_; }
    // 100x the base distance or half its far plane, whichever is nearer, never below
    // the base distance: further out the model would be cut by the far plane.
    float maxDistance() const { return maxDistance_; }
    // 1% and 100x of the height when it was last set (by the base camera or a toggle).
    float minHeight() const { return minHeight_; }
    float maxHeight() const { return maxHeight_; }

private:
    struct State {
        glm::vec3 center{0.0f};
        float yaw = 0.0f, pitch = 0.0f, distance = 0.0f;
        bool operator==(const State&) const = default;
    };

    glm::vec3 direction() const;  // unit vector from the centre to the eye
    glm::vec3 right() const;      // the view's right vector, as lookAt computes it
    void setBase(const scene::Camera& camera, const State& state);
    void setHeight(float height);  // and its dolly limits
    bool orthographic() const { return base_.projection == scene::Camera::Projection::Orthographic; }

    scene::Camera initial_;
    glm::vec3 up_{0.0f}, front_{0.0f}, side_{0.0f};  // the turntable basis: yaw 0 faces front_
    State initialState_;
    // The camera orbited: camera() gives it itself in the base state (recomputing its eye
    // from angles rounds differently and would move edge pixels against `capture`). Its
    // projection and height are the live ones, not in State: a toggle or an orthographic
    // dolly must not recompute the eye.
    scene::Camera base_;
    State baseState_;
    float minDistance_ = 0.0f, maxDistance_ = 0.0f;
    State state_;
    float minHeight_ = 0.0f, maxHeight_ = 0.0f;
};

}  // namespace vkphong::viewer
