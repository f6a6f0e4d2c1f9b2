// The shading modes a user picks with --shading: the lecture's iterations.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace vkphong::render {

enum class ShadingMode : std::uint32_t {
    Emissive = 0,  // I = ke
    Ambient = 1,   // I = ke + ka La
    Diffuse = 2,   // I = ke + ka La + sum kd Ld max(0, L.N)
};

inline constexpr std::uint32_t kShadingModeCount = 3;

std::optional<ShadingMode> parseShadingMode(std::string_view name);
const char* shadingModeName(ShadingMode mode);
std::string shadingModeList();  // "emissive, ambient, diffuse"

}  // namespace vkphong::render
