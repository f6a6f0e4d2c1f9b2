#include "viewer/probe_panel.h"

#include <imgui.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vkphong::viewer {
namespace {

std::string triple(const glm::vec3& v) {
    char text[96];
    std::snprintf(text, sizeof text, "%.6g %.6g %.6g", double(v.x), double(v.y), double(v.z));
    return text;
}

std::string head(const ProbeReport& r) {
    std::string line = "probe (";
    line.append(std::to_string(r.pixel.x)).append(",").append(std::to_string(r.pixel.y)).append("): ");
    if (!r.draw) return line.append("background");
    return line.append("node ").append(r.draw->node).append(", geometry ").append(std::to_string(r.draw->geometry))
        .append(", mesh ").append(r.draw->mesh).append(", material ").append(r.draw->material);
}

float srgbEncoded(float linear) {
    return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

// Three bars (r, g, b) for a term, each as long as its channel's value, clamped to 1.
void bars(const char* label, const glm::vec3& value) {
    ImGui::TextUnformatted(label);
    ImGui::SameLine(90.0f);
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const float width = std::max(40.0f, ImGui::GetContentRegionAvail().x), row = 4.0f;
    const ImU32 colours[3] = {IM_COL32(230, 60, 50, 255), IM_COL32(60, 200, 70, 255), IM_COL32(70, 110, 240, 255)};
    ImDrawList* draw = ImGui::GetWindowDrawList();
    for (int c = 0; c < 3; ++c) {
        const float y = at.y + 1.0f + float(c) * row;
        draw->AddRectFilled({at.x, y}, {at.x + width, y + row - 1.0f}, IM_COL32(60, 60, 60, 255));
        draw->AddRectFilled({at.x, y}, {at.x + width * std::clamp(value[c], 0.0f, 1.0f), y + row - 1.0f}, colours[c]);
    }
    ImGui::Dummy({width, 3.0f * row + 2.0f});
}

}  // namespace

glm::ivec3 probeRgb8(const glm::vec3& sum, scene::ColorEncoding encoding) {
    glm::ivec3 out;
    for (int c = 0; c < 3; ++c) {
        float v = std::clamp(sum[c], 0.0f, 1.0f);
        if (encoding == scene::ColorEncoding::Srgb) v = srgbEncoded(v);
        out[c] = int(std::lround(v * 255.0f));
    }
    return out;
}

std::vector<std::string> probeLines(const ProbeReport& r) {
    std::vector<std::string> lines{head(r)};
    if (!r.draw) return lines;
    const shader::GpuProbe& p = r.probe;
    lines.push_back("  P " + triple(p.position) + ", N " + triple(p.normal));
    lines.push_back("  ke " + triple(p.ke));
    lines.push_back("  ka La " + triple(p.ambient));
    for (std::uint32_t i = 0; i < r.lights && i < VKPHONG_MAX_LIGHTS; ++i) {
        std::string line = "  light ";
        line.append(std::to_string(i)).append(": diffuse ").append(triple(p.diffuse[i]));
        line.append(", specular ").append(triple(p.specular[i]));
        lines.push_back(line);
    }
    const glm::ivec3 rgb = probeRgb8(glm::vec3(p.sum), r.encoding);
    std::string sum = "  sum " + triple(p.sum);
    sum.append(" -> 8-bit ").append(std::to_string(rgb.r)).append(" ").append(std::to_string(rgb.g));
    lines.push_back(sum.append(" ").append(std::to_string(rgb.b)));
    return lines;
}

void probeSection(const ProbeReport& r, const std::vector<std::string>& lines) {
    for (const std::string& line : lines) ImGui::TextWrapped("%s", line.c_str());
    if (!r.draw) return;
    bars("ke", r.probe.ke);
    bars("ka La", r.probe.ambient);
    for (std::uint32_t i = 0; i < r.lights && i < VKPHONG_MAX_LIGHTS; ++i) {
        const std::string d = std::string("diffuse ").append(std::to_string(i));
        const std::string s = std::string("specular ").append(std::to_string(i));
        bars(d.c_str(), r.probe.diffuse[i]);
        bars(s.c_str(), r.probe.specular[i]);
    }
    bars("sum", r.probe.sum);
}

}  // namespace vkphong::viewer
