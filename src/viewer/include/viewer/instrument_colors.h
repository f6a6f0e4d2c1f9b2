// The colours of the viewer's depth and ID views, as shaders/instrument_view.frag
// computes them: kept here too so that the tests know what a screenshot must hold.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>

namespace vkphong::viewer {

// Draw `index`'s colour in the ID view (8-bit RGB): a fixed hash of the index, each
// channel in 55..255 so that no draw looks like the black background.
glm::ivec3 idColor(std::uint32_t index);

// The eye depths the depth view shows white (near) and black (far).
struct DepthRange {
    float near = 0.1f, far = 100.0f;
};

// The 8-bit grey of eye depth `z`: round(255 (1 - t)), t = (z - near) / (far - near)
// clamped to 0..1; the background (no depth) black.
int depthGrey(std::optional<float> z, const DepthRange& range);

// The range the depth view maps: the drawn bounds' extent along the view axis (a sphere
// of `radius` whose centre lies `distance` in front of the eye), within the camera's
// [near, far]; the camera's own when nothing is drawn or all of it lies outside.
DepthRange depthRange(std::optional<float> distance, float radius, float near, float far);

}  // namespace vkphong::viewer
