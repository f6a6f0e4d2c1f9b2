#include "light_marker_layer.h"

#include <imgui.h>

#include <algorithm>
#include <string>

namespace vkphong::viewer {
namespace {

// The light's hue at full brightness: an intensity of 3 or 0.2 shows as the same colour.
ImU32 tint(const scene::Light& light) {
    const glm::vec3 c = light.intensity;
    const float brightest = std::max({c.r, c.g, c.b});
    const glm::vec3 hue = brightest > 0.0f ? c / brightest : glm::vec3(0.5f);
    return ImGui::ColorConvertFloat4ToU32({hue.r, hue.g, hue.b, 1.0f});
}

constexpr ImU32 kOutline = IM_COL32(0, 0, 0, 200);

ImVec2 im(glm::vec2 v) { return {v.x, v.y}; }

}  // namespace

void drawLightMarkers(std::span<const scene::Light> lights, const glm::mat4& view, const glm::mat4& projection,
                      const scene::Camera& camera) {
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    const LightMarkers markers = lightMarkers(lights, markerViewFor(view, projection, {size.x, size.y}, camera));
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    // Dark under-strokes first, so a yellow cone stays visible on a white floor.
    for (const MarkerLine& line : markers.lines) draw->AddLine(im(line.from), im(line.to), kOutline, 3.0f);
    for (const MarkerLine& line : markers.lines) draw->AddLine(im(line.from), im(line.to), tint(lights[line.light]), 1.5f);
    for (const MarkerDot& dot : markers.dots) {
        draw->AddCircleFilled(im(dot.at), 6.0f, kOutline);
        draw->AddCircleFilled(im(dot.at), 4.5f, tint(lights[dot.light]));
        const std::string label = std::to_string(dot.light);
        draw->AddText(im(dot.at + glm::vec2(7.0f, -16.0f)), IM_COL32(255, 255, 255, 230), label.c_str());
    }
}

}  // namespace vkphong::viewer
