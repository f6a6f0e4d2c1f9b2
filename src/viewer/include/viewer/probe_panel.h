// The probe of a clicked pixel (docs/instruments.md, "Probe"): what the GPU recorded
// there (shared.h's GpuProbe) as lines of text, which the viewer prints once and the
// panel shows, and as coloured bars, one per term.
#pragma once

#include "shared.h"

#include "scene/draw_names.h"
#include "scene/scene.h"

#include <glm/vec2.hpp>

#include <optional>
#include <string>
#include <vector>

namespace vkphong::viewer {

struct ProbeReport {
    glm::uvec2 pixel{0};
    std::optional<scene::DrawNames> draw;  // none: the background
    shader::GpuProbe probe{};
    std::uint32_t lights = 0;  // how many of probe.diffuse/specular are the frame's
    scene::ColorEncoding encoding = scene::ColorEncoding::Linear;
};

// The 8-bit value the image holds for the sum: clamped to 0..1, sRGB-encoded when the
// image is, rounded.
glm::ivec3 probeRgb8(const glm::vec3& sum, scene::ColorEncoding encoding);

// "probe (X,Y): node NAME, geometry G, mesh M, material T", then P and N, ke, ka La,
// each light's diffuse and specular, the sum and its 8-bit value; one line for the
// background.
std::vector<std::string> probeLines(const ProbeReport& report);

// Between ImGui::Begin and End: the lines and a bar per channel of each term, its length
// the term's value (1 = the full width).
void probeSection(const ProbeReport& report, const std::vector<std::string>& lines);

}  // namespace vkphong::viewer
