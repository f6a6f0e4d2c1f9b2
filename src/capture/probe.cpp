#include "capture/probe.h"

#include "capture_setup.h"
#include "pixel_printf.h"
#include "capture/errors.h"
#include "capture/scene_input.h"

#include "gpu/device.h"
#include "render/capture.h"
#include "render/frame.h"
#include "render/renderer.h"
#include "scene/color_encoding.h"

#include <algorithm>
#include <bit>
#include <stdexcept>

namespace vkphong::capture {
namespace {

render::RendererConfig instrumentedConfig(const RenderOptions& options, const scene::Scene& scene) {
    // The instrument and probe passes are compiled from the built-in shaders: a custom
    // pair would draw pixels whose terms they do not know (checkProbeOptions says so).
    if (!options.vert.empty() || !options.frag.empty() || !options.post.empty())
        throw std::invalid_argument("the probe runs the built-in shaders only: no --vert, --frag or --post");
    render::RendererConfig config = captureRendererConfig(options, scene);
    config.instruments = true;
    return config;
}

const char* primitiveName(scene::Primitive primitive) {
    return primitive == scene::Primitive::Lines ? "lines" : "points";
}

// L at P: towards a positional light, or a directional light's own direction.
ProbeLight lightSeenFrom(const scene::Light& light, glm::vec3 P, glm::vec3 N) {
    ProbeLight seen{scene::lightTypeName(light.type), light.toLight, 0.0f};
    if (light.type != scene::Light::Type::Directional) {
        const glm::vec3 toLight = light.position - P;
        const float d = glm::length(toLight);
        seen.L = d > 0.0f ? toLight / d : glm::vec3(0.0f);  // at the light itself: none, as the shader has it
    }
    seen.LdotN = glm::dot(seen.L, N);
    return seen;
}

ProbeTerms termsOf(const shader::GpuProbe& p, std::uint32_t lights) {
    ProbeTerms terms;
    terms.ke = p.ke;
    terms.ambient = p.ambient;
    for (std::uint32_t i = 0; i < lights; ++i) {
        terms.diffuse.emplace_back(p.diffuse[i]);
        terms.specular.emplace_back(p.specular[i]);
    }
    terms.sum = p.sum;
    return terms;
}

}  // namespace

void checkProbeOptions(const RenderOptions& options) {
    if (options.scene.empty()) throw UsageError("a SCENE file is required: the pixel of its image to probe");
    if (interpolationOption(options.interpolation) == render::Interpolation::Gouraud)
        throw UsageError({Field::Interpolation,
                          " gouraud: the probe reports the terms at the pixel, but Gouraud shading interpolates "
                          "the colour from the vertices, so no terms at the pixel add up to it; probe with "
                          "phong or flat"});
}

struct ProbeSession::State {
    State(const gpu::Device& device, scene::PosedScene scene, const RenderOptions& options)
        : posed(std::move(scene)),
          shading(shadingFromOptions(options)),
          frame(render::prepareFrame(posed.scene, posed.pose, float(options.width) / float(options.height), shading)),
          config(instrumentedConfig(options, posed.scene)),
          paths(scene::nodePaths(posed.scene.root)),
          renderer(device, config),
          capture(device) {
        renderer.setScene(posed.scene);
        capture.render(renderer, frame.draws, frame.uniforms);
        const std::span<const std::uint8_t> image = capture.readback(renderer);
        rgba.assign(image.begin(), image.end());
        const std::span<const glm::uvec2> found = capture.readbackInstruments(renderer);
        ids.assign(found.begin(), found.end());
    }

    ProbeReport header(std::uint32_t x, std::uint32_t y) const;
    void addSurfaceNotes(ProbeReport& report, const scene::Draw& draw) const;

    scene::PosedScene posed;  // the meshes stay: the report names their primitive
    render::ShadingOptions shading;
    render::PreparedFrame frame;
    render::RendererConfig config;
    std::vector<std::string> paths;
    render::Renderer renderer;
    render::Capture capture;
    std::vector<std::uint8_t> rgba;
    std::vector<glm::uvec2> ids;  // per pixel: the draw's index + 1 (0: none), its eye depth's bits
};

// What every pixel's report holds, the background's included.
ProbeReport ProbeSession::State::header(std::uint32_t x, std::uint32_t y) const {
    ProbeReport report;
    report.x = x;
    report.y = y;
    report.width = config.extent.width;
    report.height = config.extent.height;
    const std::size_t at = (std::size_t(y) * report.width + x) * 4;
    std::copy_n(rgba.begin() + std::ptrdiff_t(at), 4, report.rgba8.begin());
    report.mode = render::shadingModeName(shading.mode);
    report.interpolation = render::interpolationName(shading.interpolation);
    report.term = render::termName(shading.term);
    report.color = scene::colorEncodingName(config.encoding);
    report.samples = config.samples;
    if (config.samples > 1)
        report.notes.push_back("--samples " + std::to_string(config.samples) +
                               ": rgba8 is the resolved pixel, its samples mixed; the terms are at the pixel's "
                               "centre, so rgba8 is the clamped sum only where every sample sees this draw");
    return report;
}

// Where the sum is not what the pixel shows, or the terms are not recorded.
void ProbeSession::State::addSurfaceNotes(ProbeReport& report, const scene::Draw& draw) const {
    const scene::Material& material = posed.scene.materials.at(draw.material);
    if (material.alphaMode == scene::AlphaMode::Blend)
        report.notes.push_back("material " + report.draw->names.material +
                               " is blended over what is behind it: rgba8 mixes the sum with that by alpha");
    const scene::Primitive primitive = posed.scene.meshes.at(draw.mesh).primitive;
    if (primitive != scene::Primitive::Triangles)
        report.notes.push_back("mesh " + report.draw->names.mesh + " is " + primitiveName(primitive) +
                               ", which have no normal and are lit as I = ke + ka La + kd: the probe records "
                               "only the sum");
}

ProbeSession::ProbeSession(const gpu::Instance& instance, const RenderOptions& options)
    : device_(std::make_unique<gpu::Device>(instance, gpu::DeviceOptions{options.device, {}})),
      state_(std::make_unique<State>(*device_, loadSceneWithOverrides(options), options)) {}

ProbeSession::ProbeSession(const gpu::Device& device, scene::PosedScene posed, const RenderOptions& options)
    : state_(std::make_unique<State>(device, std::move(posed), options)) {}

ProbeSession::~ProbeSession() = default;

const std::vector<std::uint8_t>& ProbeSession::rgba() const { return state_->rgba; }

ProbeReport ProbeSession::probe(std::uint32_t x, std::uint32_t y) {
    State& s = *state_;
    ProbeReport report = s.header(x, y);
    const glm::uvec2 found = s.ids.at(std::size_t(y) * report.width + x);
    const bool srgb = s.config.encoding == scene::ColorEncoding::Srgb;
    if (found.x == 0) {  // background: no draw, no terms
        if (srgb) report.notes.push_back("--color srgb: rgba8 is the background colour sRGB-encoded");
        return report;
    }
    if (srgb) report.notes.push_back("--color srgb: rgba8 is the clamped sum sRGB-encoded");
    const std::uint32_t index = found.x - 1;
    const scene::Draw& draw = s.frame.draws.at(index);
    const shader::GpuProbe& p = s.capture.probe(s.renderer, s.frame.draws, s.frame.uniforms,
                                                {index, {std::int32_t(x), std::int32_t(y)}, found.y});
    if (p.target.z != 1)
        throw std::runtime_error("probe: no fragment of draw " + std::to_string(index) + " at pixel " +
                                 std::to_string(x) + "," + std::to_string(y) + " matched the instrument pass");
    report.draw = ProbeDraw{index, scene::drawNames(s.posed.scene, s.paths, draw)};
    report.position = p.position;
    report.normal = p.normal;
    report.depth = std::bit_cast<float>(found.y);
    const std::uint32_t lights = std::min<std::uint32_t>(s.frame.uniforms.counts.x, std::uint32_t(s.frame.lights.size()));
    report.terms = termsOf(p, lights);
    report.terms->unlit = s.posed.scene.meshes.at(draw.mesh).primitive != scene::Primitive::Triangles;
    if (report.lit())
        for (std::uint32_t i = 0; i < lights; ++i)
            report.lights.push_back(lightSeenFrom(s.frame.lights[i], report.position, report.normal));
    for (int c = 0; c < 3; ++c) report.clamped[c] = report.terms->sum[c] < 0.0f || report.terms->sum[c] > 1.0f;
    s.addSurfaceNotes(report, draw);
    return report;
}

std::optional<ProbeReport> probePixel(const ProbeOptions& options) {
    const RenderOptions& ro = options.render;
    checkProbeOptions(ro);
    const std::optional<render::Pixel> pixel = pixelOption(options.pixel, ro);
    if (!pixel) throw UsageError({Field::Pixel, ": required, X,Y (0,0 is the top left pixel)"});
    gpu::Instance instance({ro.validate || gpu::validationRequestedByEnvironment(), {}, {}});
    std::optional<ProbeReport> report;
    {
        ProbeSession session(instance, ro);
        report = session.probe(pixel->x, pixel->y);
    }  // every device object gone: the layer has said all it will
    if (validationFailed(instance)) return std::nullopt;
    return report;
}

}  // namespace vkphong::capture
