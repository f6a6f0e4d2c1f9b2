#include "uniform_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

namespace vkphong::viewer {
namespace {

bool namesAColor(const std::string& name) {
    std::string lower = name;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
    return lower.find("color") != std::string::npos || lower.find("colour") != std::string::npos;
}

// The comment's range; without one, 0 to 1 widened to take in the value.
glsl::UserRange rangeOf(const glsl::UserMember& m, std::span<const float> value) {
    if (m.range) return *m.range;
    glsl::UserRange range{0.0f, 1.0f};
    for (float v : value) range = {std::min(range.min, v), std::max(range.max, v)};
    return range;
}

bool memberControl(const glsl::UserMember& m, std::vector<float>& v, const glsl::UserRange& r) {
    const char* label = m.name.c_str();
    const auto n = static_cast<int>(v.size());
    if (m.type == glsl::UserType::Int) {
        int i = static_cast<int>(v[0]);
        const bool changed = ImGui::SliderInt(label, &i, int(r.min), int(r.max));
        v[0] = float(i);
        return changed;
    }
    if (namesAColor(m.name) && n == 3) return ImGui::ColorEdit3(label, v.data());
    if (namesAColor(m.name) && n == 4) return ImGui::ColorEdit4(label, v.data());
    return ImGui::SliderScalarN(label, ImGuiDataType_Float, v.data(), n, &r.min, &r.max, "%.3f");
}

}  // namespace

void uniformControls(glsl::UserValues& values) {
    if (values.members().empty() || !ImGui::CollapsingHeader("uniforms", ImGuiTreeNodeFlags_DefaultOpen)) return;
    for (std::size_t i = 0; i < values.members().size(); ++i) {
        const glsl::UserMember& m = values.members()[i];
        if (!m.live) {
            ImGui::TextDisabled("%s: optimised away (main() never reads it)", m.name.c_str());
            continue;
        }
        std::vector<float> v(values.value(i).begin(), values.value(i).end());
        if (memberControl(m, v, rangeOf(m, v))) values.setMember(i, v);
    }
}

}  // namespace vkphong::viewer
