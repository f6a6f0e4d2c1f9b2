#include "view.h"

#include "cli_checks.h"
#include "common_options.h"

#include "capture/errors.h"
#include "capture/metadata.h"
#include "capture/output_check.h"
#include "capture/playground_inputs.h"
#include "capture/scene_input.h"

#include "image/image_limits.h"
#include "io/sha256.h"
#include "scene/draw_names.h"
#include "viewer/view_window.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <optional>
#include <string_view>

using namespace vkphong::capture;

namespace vkphong::app {
namespace {

// One side of a --resize-script size: a whole number 1 to kMaxImageSide, all of `text`.
std::optional<uint32_t> sizeSide(std::string_view text) {
    uint32_t side = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), side);
    if (error != std::errc() || end != text.data() + text.size() || side == 0 || side > image::kMaxImageSide) return std::nullopt;
    return side;
}

// "WxH" or "WxH,WxH,..." from --resize-script, read whole: "1x1,800x600" is two sizes,
// "1x1junk" is refused (sscanf stopped at the first size and ignored the rest).
std::vector<VkExtent2D> parseSizes(const std::string& text) {
    std::vector<VkExtent2D> sizes;
    for (std::size_t start = 0; start <= text.size();) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        const std::string_view size = std::string_view(text).substr(start, comma - start);
        const std::size_t x = size.find('x');
        const auto w = sizeSide(size.substr(0, x)), h = x == size.npos ? std::nullopt : sizeSide(size.substr(x + 1));
        if (!w || !h)
            throw UsageError("--resize-script " + text + ": expected WIDTHxHEIGHT (1 to " +
                             std::to_string(image::kMaxImageSide) + " each), or several "
                             "separated by commas");
        sizes.push_back({*w, *h});
        start = comma + 1;
    }
    return sizes;
}

// --probe X,Y: two whole numbers inside the window.
glm::uvec2 probePixel(const std::string& text, const RenderOptions& ro) {
    const std::size_t comma = text.find(',');
    glm::uvec2 at{0};
    const auto whole = [](std::string_view part, uint32_t& out) {
        const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), out);
        return error == std::errc() && end == part.data() + part.size() && !part.empty();
    };
    if (comma == std::string::npos || !whole(std::string_view(text).substr(0, comma), at.x) ||
        !whole(std::string_view(text).substr(comma + 1), at.y) || at.x >= ro.width || at.y >= ro.height)
        throw UsageError(std::string("--probe ").append(text).append(": expected X,Y inside the ")
                             .append(std::to_string(ro.width)).append("x").append(std::to_string(ro.height))
                             .append(" window (0,0 is the top left pixel)"));
    return at;
}

// --select PATH: a node path as inspect names it (scene/draw_names.h), e.g. world/base.
uint32_t selectedNode(const std::string& path, const scene::Scene& scene) {
    const std::vector<std::string> paths = scene::nodePaths(scene.root);
    const auto found = std::find(paths.begin(), paths.end(), path);
    if (found == paths.end())
        throw UsageError(std::string("--select ").append(path).append(": no node of that path (the first is ")
                             .append(paths.front()).append(")"));
    return uint32_t(found - paths.begin());
}

// The instruments draw with their own builds of the built-in shaders (docs/instruments.md).
void setInstruments(const ViewOptions& options, viewer::ViewerConfig& config) {
    const RenderOptions& ro = options.render;
    config.view = *viewer::parseViewMode(options.view);  // CLI11 checked the name
    config.draws = options.draws;
    if (!options.probe.empty()) config.probe = probePixel(options.probe, ro);
    const bool wanted = config.view != viewer::ViewMode::Color || config.probe;
    if (wanted && (!ro.vert.empty() || !ro.frag.empty()))
        throw UsageError(std::string("--view ").append(options.view).append(options.probe.empty() ? "" : " and --probe")
                             .append(": the instruments need the built-in shaders, not --vert or --frag"));
}

viewer::ViewerConfig viewerConfig(const ViewOptions& options) {
    const RenderOptions& ro = options.render;
    viewer::ViewerConfig config;
    // With no scene the shader is what is watched and named, and F12 writes beside it.
    config.noScene = ro.scene.empty();
    config.scenePath = config.noScene ? ro.frag : ro.scene;
    config.loadScene = [ro] { return loadSceneWithOverrides(ro); };
    config.shaders = config.noScene ? render::shaderPaths() : render::shaderPaths(ro.vert, ro.frag);
    const std::filesystem::path& screen = config.noScene ? ro.frag : ro.post;
    if (!screen.empty()) config.screenShaders = render::screenShaderPaths(screen, !config.noScene);
    config.playground = [ro](const glsl::UserInputs& user, std::span<const scene::Parameter> parameters) {
        PlaygroundInputs inputs = playgroundInputs(ro, user, parameters);
        viewer::ViewerConfig::Playground playground{inputs.user, std::move(inputs.values), userSetContents(inputs), {}};
        for (const BoundTexture& t : inputs.textures) playground.files.push_back(t.file);
        return playground;
    };
    config.shading = shadingFromOptions(ro);
    if (!ro.color.empty()) config.color = colorEncodingOption(ro, nullptr);
    config.samples = ro.samples;
    config.device = ro.device;
    config.frames = options.frames;
    config.showPanel = !options.noUi;
    config.vsync = !options.noVsync;
    config.bench = options.bench;
    config.keepLastFrame = !options.screenshot.empty();
    config.reportEvery = options.reportEvery;
    config.time = options.render.time;
    for (const std::string& s : options.resizes)
        for (const VkExtent2D size : parseSizes(s)) config.resizes.push_back(size);
    if (!options.noMetadata)
        config.metadata = [scene = config.scenePath, command = options.commandLine](
                              const std::vector<scene::Parameter>& parameters, const render::ShadingOptions& shading,
                              scene::ColorEncoding color, float time, VkPhysicalDevice device) {
            // The scene file as it is now: the viewer reloads it when it changes.
            const CaptureProvenance origin{io::sha256HexOfFile(scene), command, time};
            return captureMetadata(origin, parameters, shading, color, device);
        };
    // `--screenshot -` puts the PNG on stdout: the progress lines go to stderr.
    config.info = options.screenshot == "-" ? stderr : stdout;
    setInstruments(options, config);
    return config;
}

}  // namespace

int runView(const ViewOptions& options) {
    const RenderOptions& ro = options.render;
    checkSceneOrShader(ro);
    viewer::ViewerConfig config = viewerConfig(options);
    // Checked now, not at exit: a bad path must not cost the user the session.
    const std::optional<io::OutputFile> screenshotFile =
        options.screenshot.empty() ? std::nullopt : std::optional(checkedOutput(options.screenshot, ro));
    scene::PosedScene posed = loadSceneWithOverrides(ro);  // a bad scene is refused before any window opens
    if (!options.select.empty()) config.selectNode = selectedNode(options.select, posed.scene);
    const viewer::WindowRun run =
        viewer::runInWindow(std::move(config), std::move(posed), ro.width, ro.height, ro.validate, [&] {
            if (screenshotFile) screenshotFile->refuseInputs();  // the shaders are read now too
        });
    if (validationFailed(run.validationMessages)) return kExitFailure;
    if (!run.lastFrame.empty()) screenshotFile->write(run.lastFrame);
    return kExitOk;
}

CLI::App* addViewCommand(CLI::App& app, ViewOptions& view, std::filesystem::path& confine) {
    CLI::App* cmd = app.add_subcommand("view", "Open the scene in a window (orbit camera, sliders, reload)");
    addRenderOptions(*cmd, view.render);
    cmd->add_option("--frames", view.frames, "Quit after this many presented frames (0: run until closed)")
        ->check(integerIn(0, 1 << 30));
    cmd->add_option("--screenshot", view.screenshot, "Write the last presented frame to this PNG");
    cmd->add_flag("--no-ui", view.noUi, "Start with the panel hidden (F1 toggles it)");
    cmd->add_flag("--no-metadata", view.noMetadata, "Screenshots (--screenshot, F12) without provenance tEXt chunks");
    addConfineOption(*cmd, confine);
    cmd->add_flag("--no-vsync", view.noVsync, "Present with MAILBOX or IMMEDIATE instead of FIFO");
    cmd->add_flag("--bench", view.bench, "Print median and p99 frame time at exit");
    cmd->add_option("--view", view.view, "The image at the start: color (lit), depth (near white) or ids (a colour per draw); key V")
        ->check(CLI::IsMember({"color", "depth", "ids"}));
    cmd->add_option("--draws", view.draws, "Draw stepping: only the first K draws at the start (keys , and .)")
        ->check(integerIn(0, 1 << 30));
    cmd->add_option("--probe", view.probe, "Probe pixel X,Y once the first frame is up, as a click there does");
    cmd->add_option("--select", view.select, "Select the scene tree's node of this path (world/base): its draws tinted");
    cmd->add_option("--resize-script", view.resizes, "Test hook: window sizes WxH, applied one every 10 frames")
        ->group("");  // hidden from --help
    cmd->add_option("--report-every", view.reportEvery, "Bench hook: frame count and resident memory every N frames")
        ->check(integerIn(0, 1 << 30))
        ->group("");
    return cmd;
}

}  // namespace vkphong::app
