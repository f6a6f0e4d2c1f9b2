// `vkphong probe SCENE --pixel X,Y` (docs/cli.md, "probe"): a frame rendered as capture
// renders it, with the renderer's instruments on, and what made one pixel its colour:
// the draw that covers it, P and N there, and each term of
//     I = ke + ka La + sum_i (kd Ld max(0, L.N) + specular)
// as the GPU computed it (render::Capture::probe), with the 8-bit value the image holds.
// The report's shape serves the command's text and JSON and could serve the viewer's panel.
#pragma once

#include "capture/render_options.h"

#include "gpu/device.h"
#include "gpu/instance.h"
#include "scene/pose.h"
#include "scene/draw_names.h"

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace vkphong::capture {

struct ProbeOptions {
    RenderOptions render;
    std::string pixel;  // --pixel X,Y, 0,0 the top left pixel
};

// The terms at the pixel, each light's after its attenuation and spot factor; a term the
// shading mode or --term leaves out is 0.
struct ProbeTerms {
    glm::vec3 ke{0.0f};
    glm::vec3 ambient{0.0f};             // ka La
    std::vector<glm::vec3> diffuse;      // per light: kd Ld max(0, L.N)
    std::vector<glm::vec3> specular;     // per light: ks Ld max(0, R.V)^n or max(0, N.H)^n
    glm::vec3 sum{0.0f};                 // I, before the 8-bit target clamps it
    // Lines and points are lit by the unlit rule (docs/shaders.md, "Points and lines"),
    // whose terms the probe does not record: only the sum holds.
    bool unlit = false;
};

// A light as the pixel sees it, for the reader: its type and the unit vector L from P
// towards it (the light's direction for a directional light), and L.N.
struct ProbeLight {
    std::string type;  // directional, point, spot
    glm::vec3 L{0.0f};
    float LdotN = 0.0f;
};

struct ProbeDraw {
    std::uint32_t index = 0;  // in the draw list (inspect's order)
    scene::DrawNames names;
};

struct ProbeReport {
    std::uint32_t x = 0, y = 0, width = 0, height = 0;
    std::array<std::uint8_t, 4> rgba8{};  // the image's bytes at the pixel
    std::string mode, interpolation, term, color;  // the shading choices, the colour encoding
    std::uint32_t samples = 1;
    // None for a background pixel; then the fields below are unset or empty.
    std::optional<ProbeDraw> draw;
    glm::vec3 position{0.0f}, normal{0.0f};  // P and N (as lit), world space; N only where lit()
    float depth = 0.0f;                      // eye-space z along the view axis
    std::optional<ProbeTerms> terms;         // none for background and for lines and points
    std::vector<ProbeLight> lights;  // where lit()
    std::array<bool, 3> clamped{};  // which of r, g, b the sum has outside [0, 1]
    std::vector<std::string> notes;  // where the sum and rgba8 part ways (samples, sRGB, blending)

    // A triangle's fragment: the terms, N and each light's L.N hold (lines and points have no N).
    bool lit() const { return terms && !terms->unlit; }
};

// Refuses what the probe cannot report: --vert, --frag, --post (the probe runs the built-in
// shaders, and a post pass rewrites the image) and --interpolation gouraud (the colour is
// interpolated from the vertices, so no per-pixel terms add up to it). Throws UsageError.
void checkProbeOptions(const RenderOptions& options);

// The scene loaded with its overrides, rendered once at the options' size with the
// instruments on; then any pixel probed. Device objects live as long as the session.
class ProbeSession {
public:
    ProbeSession(const gpu::Instance& instance, const RenderOptions& options);
    // `posed` (loaded and posed by the caller) on the caller's device, which must outlive
    // the session; options.scene is not read again.
    ProbeSession(const gpu::Device& device, scene::PosedScene posed, const RenderOptions& options);
    ~ProbeSession();
    ProbeSession(const ProbeSession&) = delete;
    ProbeSession& operator=(const ProbeSession&) = delete;

    // Pixel (x, y) of the image, 0,0 top left; x < width, y < height.
    ProbeReport probe(std::uint32_t x, std::uint32_t y);
    // The image as capture writes it, RGBA8, top row first.
    const std::vector<std::uint8_t>& rgba() const;

private:
    struct State;
    std::unique_ptr<gpu::Device> device_;  // the session's own, unless the caller gave one
    std::unique_ptr<State> state_;
};

// The whole command: the options checked, the pixel parsed and checked against the size,
// the session, its probe. None when the validation layer (--validate) reported anything,
// which it has then said on stderr: the run fails with status 1.
std::optional<ProbeReport> probePixel(const ProbeOptions& options);

// The report as docs/cli.md shows it: JSON (one object, a newline) and the text table.
std::string probeJson(const ProbeReport& report);
std::string probeText(const ProbeReport& report);

}  // namespace vkphong::capture
