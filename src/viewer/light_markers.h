// Where the viewer draws each light, in window pixels: a dot at a point or spot light's
// world position, a spot's cone as lines from the apex to a rim circle, and for a
// directional light an arrow from where it comes from towards the scene's centre.
// Plain math (no ImGui) so it is tested against closed forms; light_marker_layer.h
// draws the result.
#pragma once

#include "scene/scene.h"

#include <cstddef>
#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <vector>

namespace vkphong::viewer {

// The frame's camera (render::makeFrameUniforms' view and projection: Vulkan clip space,
// y down, depth 0..1) and the window's size in pixels.
struct MarkerView {
    glm::mat4 view{1.0f}, projection{1.0f};
    glm::vec2 extent{1.0f};
    glm::vec3 sceneCentre{0.0f};  // where directional arrows point
    float length = 1.0f;          // world length of a cone's side and of an arrow
};

struct MarkerDot {
    glm::vec2 at;
    std::size_t light;  // index into the lights given
};

struct MarkerLine {
    glm::vec2 from, to;
    std::size_t light;
};

struct LightMarkers {
    std::vector<MarkerDot> dots;
    std::vector<MarkerLine> lines;
};

// Lines from a spot's apex to its rim, and the rim as a polygon of this many sides.
inline constexpr int kConeSides = 12;

// The marker view of a frame seen through `camera` with these matrices, in a window of
// `extent` pixels: arrows point at the camera's centre (the orbit's, what the view is
// about), and cones and arrows are a quarter of the eye's distance from it long, so they
// keep their size on screen as the view dollies.
MarkerView markerViewFor(const glm::mat4& view, const glm::mat4& projection, glm::vec2 extent,
                         const scene::Camera& camera);

// `world` in window pixels; none when it is behind the near plane (clip z < 0).
std::optional<glm::vec2> projectPoint(const MarkerView& view, glm::vec3 world);

// The part of the segment in front of the near plane, in window pixels; none if none is.
std::optional<MarkerLine> projectSegment(const MarkerView& view, glm::vec3 a, glm::vec3 b, std::size_t light);

// The cone's rim: kConeSides points at slant distance `length` from the apex, each at
// `cutoff` degrees from the spot's direction (a cutoff of 180 has no cone: none).
std::vector<glm::vec3> coneRim(const scene::Light& spot, float length);

// Every light's marker, clipped to what is in front of the eye. `lights` are in world
// space (what the frame is lit by).
LightMarkers lightMarkers(std::span<const scene::Light> lights, const MarkerView& view);

}  // namespace vkphong::viewer
