#include "render/shading.h"

#include "shared.h"

#include <array>

namespace vkphong::render {
namespace {

constexpr std::array kModes{ShadingMode::Emissive, ShadingMode::Ambient, ShadingMode::Diffuse, ShadingMode::Phong,
                            ShadingMode::Blinn};
// Listed from the coarsest to the finest, as the help text names them.
constexpr std::array kInterpolations{Interpolation::Flat, Interpolation::Gouraud, Interpolation::Phong};
constexpr std::array kTerms{Term::All, Term::Emissive, Term::Ambient, Term::Diffuse, Term::Specular};

static_assert(kModes.size() == kShadingModeCount);
static_assert(static_cast<std::uint32_t>(ShadingMode::Emissive) == SHADING_EMISSIVE);
static_assert(static_cast<std::uint32_t>(ShadingMode::Ambient) == SHADING_AMBIENT);
static_assert(static_cast<std::uint32_t>(ShadingMode::Diffuse) == SHADING_DIFFUSE);
static_assert(static_cast<std::uint32_t>(ShadingMode::Phong) == SHADING_PHONG);
static_assert(static_cast<std::uint32_t>(ShadingMode::Blinn) == SHADING_BLINN);
static_assert(static_cast<std::uint32_t>(Interpolation::Phong) == INTERPOLATION_PHONG);
static_assert(static_cast<std::uint32_t>(Interpolation::Gouraud) == INTERPOLATION_GOURAUD);
static_assert(static_cast<std::uint32_t>(Interpolation::Flat) == INTERPOLATION_FLAT);
static_assert(static_cast<std::uint32_t>(Term::All) == TERM_ALL);
static_assert(static_cast<std::uint32_t>(Term::Emissive) == TERM_EMISSIVE);
static_assert(static_cast<std::uint32_t>(Term::Ambient) == TERM_AMBIENT);
static_assert(static_cast<std::uint32_t>(Term::Diffuse) == TERM_DIFFUSE);
static_assert(static_cast<std::uint32_t>(Term::Specular) == TERM_SPECULAR);

template <typename E, std::size_t N>
std::optional<E> parse(const std::array<E, N>& values, std::string_view name, const char* (*nameOf)(E)) {
    for (E value : values)
        if (name == nameOf(value)) return value;
    return std::nullopt;
}

template <typename E, std::size_t N>
std::string list(const std::array<E, N>& values, const char* (*nameOf)(E)) {
    std::string text;
    for (E value : values) text += (text.empty() ? "" : ", ") + std::string(nameOf(value));
    return text;
}

}  // namespace

const char* shadingModeName(ShadingMode mode) {
    switch (mode) {
    case ShadingMode::Emissive: return "emissive";
    case ShadingMode::Ambient: return "ambient";
    case ShadingMode::Diffuse: return "diffuse";
    case ShadingMode::Phong: return "phong";
    case ShadingMode::Blinn: return "blinn";
    }
    return "?";
}

const char* interpolationName(Interpolation interpolation) {
    switch (interpolation) {
    case Interpolation::Phong: return "phong";
    case Interpolation::Gouraud: return "gouraud";
    case Interpolation::Flat: return "flat";
    }
    return "?";
}

const char* termName(Term term) {
    switch (term) {
    case Term::All: return "all";
    case Term::Emissive: return "ke";
    case Term::Ambient: return "ambient";
    case Term::Diffuse: return "diffuse";
    case Term::Specular: return "specular";
    }
    return "?";
}

std::optional<ShadingMode> parseShadingMode(std::string_view name) { return parse(kModes, name, shadingModeName); }
std::optional<Interpolation> parseInterpolation(std::string_view name) {
    return parse(kInterpolations, name, interpolationName);
}
std::optional<Term> parseTerm(std::string_view name) { return parse(kTerms, name, termName); }

std::string shadingModeList() { return list(kModes, shadingModeName); }
std::string interpolationList() { return list(kInterpolations, interpolationName); }
std::string termList() { return list(kTerms, termName); }

std::vector<IgnoredChoice> ignoredChoices(const ShadingOptions& shading, bool readsMode, bool readsInterpolation,
                                          bool readsTerm) {
    using Which = IgnoredChoice::Which;
    const ShadingOptions defaults;
    std::vector<IgnoredChoice> ignored;
    if (shading.mode != defaults.mode && !readsMode) ignored.push_back({Which::Mode, shadingModeName(shading.mode)});
    if (shading.interpolation != defaults.interpolation && !readsInterpolation)
        ignored.push_back({Which::Interpolation, interpolationName(shading.interpolation)});
    if (shading.term != defaults.term && !readsTerm) ignored.push_back({Which::Term, termName(shading.term)});
    return ignored;
}

}  // namespace vkphong::render
