#include "shading.h"

#include "shared.h"

#include <array>

namespace vkphong::render {
namespace {

constexpr std::array kModes{ShadingMode::Emissive, ShadingMode::Ambient, ShadingMode::Diffuse};

static_assert(static_cast<std::uint32_t>(ShadingMode::Emissive) == SHADING_EMISSIVE);
static_assert(static_cast<std::uint32_t>(ShadingMode::Ambient) == SHADING_AMBIENT);
static_assert(static_cast<std::uint32_t>(ShadingMode::Diffuse) == SHADING_DIFFUSE);

}  // namespace

const char* shadingModeName(ShadingMode mode) {
    switch (mode) {
    case ShadingMode::Emissive: return "emissive";
    case ShadingMode::Ambient: return "ambient";
    case ShadingMode::Diffuse: return "diffuse";
    }
    return "?";
}

std::optional<ShadingMode> parseShadingMode(std::string_view name) {
    for (ShadingMode mode : kModes)
        if (name == shadingModeName(mode)) return mode;
    return std::nullopt;
}

std::string shadingModeList() {
    std::string list;
    for (ShadingMode mode : kModes) list += (list.empty() ? "" : ", ") + std::string(shadingModeName(mode));
    return list;
}

}  // namespace vkphong::render
