// The light markers (light_markers.h) drawn into ImGui's background draw list: behind
// the panel, over the frame, and only where the UI layer is drawn (never in --no-ui
// screenshots, which stay byte-equal to capture).
#pragma once

#include "light_markers.h"

#include <span>

namespace vkphong::viewer {

// Between ImguiLayer::newFrame() and its record(). Each light's marker is tinted by its
// intensity's hue and labelled with its number in the panel ("light N").
// `view` and `projection` are the frame's (render::makeFrameUniforms); the window's size
// is ImGui's display size, the space its draw lists are in.
void drawLightMarkers(std::span<const scene::Light> lights, const glm::mat4& view, const glm::mat4& projection,
                      const scene::Camera& camera);

}  // namespace vkphong::viewer
