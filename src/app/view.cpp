#include "view.h"

#include "errors.h"
#include "metadata.h"
#include "output_check.h"
#include "scene_input.h"

#include "gpu/glsl_compiler.h"
#include "gpu/instance.h"
#include "io/sha256.h"
#include "viewer/viewer.h"

#include <cstdio>

namespace vkphong::app {
namespace {

// "WxH" from --resize-script.
VkExtent2D parseSize(const std::string& text) {
    unsigned w = 0, h = 0;
    if (std::sscanf(text.c_str(), "%ux%u", &w, &h) != 2 || w == 0 || h == 0)
        throw UsageError("--resize-script " + text + ": expected WIDTHxHEIGHT");
    return {w, h};
}

viewer::ViewerConfig viewerConfig(const ViewOptions& options) {
    const RenderOptions& ro = options.render;
    viewer::ViewerConfig config;
    config.scenePath = ro.scene;
    config.loadScene = [ro] { return loadSceneWithOverrides(ro); };
    config.shaders = render::shaderPaths(ro.vert, ro.frag);
    config.shading = shadingFromOptions(ro);
    config.samples = ro.samples;
    config.device = ro.device;
    config.frames = options.frames;
    config.showPanel = !options.noUi;
    config.vsync = !options.noVsync;
    config.bench = options.bench;
    config.keepLastFrame = !options.screenshot.empty();
    config.reportEvery = options.reportEvery;
    config.time = options.render.time;
    for (const std::string& s : options.resizes) config.resizes.push_back(parseSize(s));
    if (!options.noMetadata)
        config.metadata = [scene = ro.scene, command = options.commandLine](
                              const std::vector<scene::Parameter>& parameters, const render::ShadingOptions& shading,
                              float time, VkPhysicalDevice device) {
            // The scene file as it is now: the viewer reloads it when it changes.
            const CaptureProvenance origin{io::sha256HexOfFile(scene), command, time};
            return captureMetadata(origin, parameters, shading, device);
        };
    // `--screenshot -` puts the PNG on stdout: the progress lines go to stderr.
    config.info = options.screenshot == "-" ? stderr : stdout;
    return config;
}

}  // namespace

int runView(const ViewOptions& options) {
    const RenderOptions& ro = options.render;
    viewer::ViewerConfig config = viewerConfig(options);
    // Checked now, not at exit: a bad path must not cost the user the session.
    const std::optional<io::OutputFile> screenshotFile =
        options.screenshot.empty() ? std::nullopt : std::optional(checkedOutput(options.screenshot, ro));
    scene::Scene scene = loadSceneWithOverrides(ro);  // a bad scene is refused before any window opens

    platform::Window window(static_cast<int>(ro.width), static_cast<int>(ro.height), "vkphong");
    gpu::Instance instance({ro.validate || gpu::validationRequestedByEnvironment(),
                            platform::Window::requiredInstanceExtensions()});
    std::vector<uint8_t> screenshot;
    {
        viewer::Viewer viewer(instance, window, std::move(config), std::move(scene));
        if (screenshotFile) screenshotFile->refuseInputs();  // the shaders are read now too
        viewer.run();
        screenshot = viewer.lastFramePng();
    }  // all device objects are gone: the layer has reported any leak by now
    if (validationFailed(instance)) return kExitFailure;
    if (!screenshot.empty()) screenshotFile->write(screenshot);
    return kExitOk;
}

}  // namespace vkphong::app
