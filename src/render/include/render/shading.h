// The shading choices a user makes on the command line: --shading (the lecture's
// iterations, then the specular terms), --interpolation and --term.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vkphong::render {

enum class ShadingMode : std::uint32_t {
    Emissive = 0,  // I = ke
    Ambient = 1,   // I = ke + ka La
    Diffuse = 2,   // I = ke + ka La + sum kd Ld max(0, L.N)
    Phong = 3,     // diffuse + sum ks Ld max(0, R.V)^n
    Blinn = 4,     // diffuse + sum ks Ld max(0, N.H)^n
};

inline constexpr std::uint32_t kShadingModeCount = 5;

// Where the equation is evaluated.
enum class Interpolation : std::uint32_t {
    Phong = 0,    // per fragment, with the interpolated vertex normal (the default)
    Gouraud = 1,  // per vertex, the colour interpolated
    Flat = 2,     // per fragment, with the face's own normal
};

// Which term of the equation the image shows.
enum class Term : std::uint32_t {
    All = 0,
    Emissive = 1,  // ke
    Ambient = 2,   // ka La
    Diffuse = 3,   // sum kd Ld max(0, L.N)
    Specular = 4,  // sum ks Ld (R.V or N.H)^n
};

// What makeFrameUniforms needs; a mode alone means per-fragment lighting, all terms.
struct ShadingOptions {
    ShadingOptions(ShadingMode m = ShadingMode::Diffuse, Interpolation i = Interpolation::Phong, Term t = Term::All)
        : mode(m), interpolation(i), term(t) {}
    ShadingMode mode;
    Interpolation interpolation;
    Term term;
};

std::optional<ShadingMode> parseShadingMode(std::string_view name);
const char* shadingModeName(ShadingMode mode);
std::string shadingModeList();  // "emissive, ambient, diffuse, phong, blinn"

std::optional<Interpolation> parseInterpolation(std::string_view name);
const char* interpolationName(Interpolation interpolation);
std::string interpolationList();  // "flat, gouraud, phong"

std::optional<Term> parseTerm(std::string_view name);
const char* termName(Term term);
std::string termList();  // "all, ke, ambient, diffuse, specular"

// A choice of `shading` away from its default that a fragment shader never reads
// (docs/shaders.md, "Warnings"): which one, and its value's name ("phong").
struct IgnoredChoice {
    enum class Which { Mode, Interpolation, Term } which;
    std::string value;
};
// The reads are glsl::UserInputs' readsShading, readsInterpolation and readsTerm.
std::vector<IgnoredChoice> ignoredChoices(const ShadingOptions& shading, bool readsMode, bool readsInterpolation,
                                          bool readsTerm);

}  // namespace vkphong::render
