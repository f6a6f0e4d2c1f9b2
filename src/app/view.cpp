#include "view.h"

#include "errors.h"
#include "file_watch.h"
#include "output_check.h"
#include "imgui_layer.h"
#include "presenter.h"
#include "scene_input.h"
#include "swapchain_copy.h"
#include "viewer_input.h"
#include "viewer_panel.h"

#include "gpu/glsl_compiler.h"
#include "gpu/instance.h"
#include "render/frame.h"
#include "render/png_file.h"
#include "render/renderer.h"
#include "render/shader_files.h"
#include "scene/loader.h"
#include "scene/traverse.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <csignal>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <optional>

namespace vkphong::app {
namespace {

using Clock = std::chrono::steady_clock;

// SIGINT/SIGTERM end the loop like closing the window, so --screenshot is still written.
volatile std::sig_atomic_t gStop = 0;

// Where the viewer's progress lines go: stdout, unless `--screenshot -` puts the PNG there.
std::FILE* gInfo = stdout;
void requestStop(int) { gStop = 1; }

// "WxH" from --resize-script.
VkExtent2D parseSize(const std::string& text) {
    unsigned w = 0, h = 0;
    if (std::sscanf(text.c_str(), "%ux%u", &w, &h) != 2 || w == 0 || h == 0)
        throw UsageError("--resize-script " + text + ": expected WIDTHxHEIGHT");
    return {w, h};
}

double median(const std::deque<double>& values) {
    std::vector<double> sorted(values.begin(), values.end());
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
    return sorted[sorted.size() / 2];
}

// Time between presents: every frame for --bench, the median of the last 60 for the panel.
struct FrameTimes {
    std::vector<double> all;
    std::deque<double> recent;
    float medianMs = 0.0f;
    Clock::time_point last = Clock::now();

    void tick(int presented, bool keepAll) {
        const Clock::time_point now = Clock::now();
        const double ms = std::chrono::duration<double, std::milli>(now - last).count();
        last = now;
        if (presented < 2) return;  // the first frame includes lavapipe's shader compilation
        if (keepAll) all.push_back(ms);
        recent.push_back(ms);
        if (recent.size() > 60) recent.pop_front();
        medianMs = float(median(recent));
    }
};

void printFrameTimes(std::vector<double> ms) {
    if (ms.empty()) return;
    std::sort(ms.begin(), ms.end());
    const char* threads = std::getenv("LP_NUM_THREADS");
    std::fprintf(gInfo, "vkphong view: %zu frames, median %.3f ms, p99 %.3f ms (LP_NUM_THREADS=%s)\n", ms.size(),
                ms[ms.size() / 2], ms[std::min(ms.size() - 1, ms.size() * 99 / 100)], threads ? threads : "unset");
}

// What the window shows: the scene as loaded, edited by the panel, and its controllers.
struct ViewerState {
    scene::Scene scene;
    scene::Controls controls;
    scene::OrbitCamera camera;
    std::string error;        // the last failed scene reload
    std::string shaderError;  // the last failed shader reload
    std::string note;         // where the last screenshot went
    bool announcePresent = false;  // print the time of the next present (reload latency)

    ViewerState(scene::Scene s, uint32_t shading)
        : scene(std::move(s)), controls(scene, render::kShadingModeCount, shading), camera(scene.camera) {}
};

// Reloads the scene file after a change; keeps the last good scene on failure.
bool reloadScene(ViewerState& state, const RenderOptions& options) {
    try {
        scene::Scene next = loadSceneWithOverrides(options);
        state.controls.adoptScene(next);
        state.scene = std::move(next);
        state.error.clear();
        std::fprintf(gInfo, "vkphong view: reloaded %s\n", options.scene.string().c_str());
        std::fflush(gInfo);
        return true;
    } catch (const std::exception& e) {
        state.error = e.what();
        std::fprintf(stderr, "vkphong: error: %s (keeping the last good scene)\n", e.what());
        return false;
    }
}

// Realtime clock in microseconds: comparable with file modification times (bench/).
long long realtimeMicros() {
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
        .count();
}

// Recompiles the shaders after an edit (or F5); keeps the last good ones on failure.
void reloadShaders(ViewerState& state, render::ShaderFiles& files, FileWatch& watch, render::Renderer& renderer,
                   const gpu::Device& device) {
    const std::optional<std::string> error = files.reloadInto(renderer, device);
    watch.watch(files.dependencies());  // includes may have changed
    if (error) {
        state.shaderError = *error;
        std::fprintf(stderr, "vkphong: error: %s\n(keeping the last good shaders)\n", error->c_str());
        return;
    }
    state.shaderError.clear();
    state.announcePresent = true;
    std::fprintf(gInfo, "vkphong view: shaders reloaded\n");
    std::fflush(gInfo);
}

// --bench: real-time stamps of the first frame and of the first frame after a shader
// reload, which bench/reload_bench compares with process start and file mtimes.
void announcePresent(int presented, const ViewerState& state) {
    if (presented == 1) std::fprintf(gInfo, "vkphong view: first frame presented at %lld us\n", realtimeMicros());
    if (state.announcePresent) std::fprintf(gInfo, "vkphong view: new shaders presented at %lld us\n", realtimeMicros());
    std::fflush(gInfo);
}

std::filesystem::path shaderPath(const std::filesystem::path& custom, const char* builtin) {
    return custom.empty() ? gpu::builtinShaderDir() / builtin : custom;
}

// The first shaders, compiled through `files` so that its dependencies (every include)
// are known before the first frame and watched from the start. Custom shaders that fail
// are bad input; built-in ones whose source is missing or broken fall back to the
// SPIR-V built into the binary, with the error shown.
render::ShaderCode initialShaders(const RenderOptions& options, render::ShaderFiles& files, ViewerState& state) {
    render::ShaderFiles::Compiled compiled = files.compile();
    if (compiled.errors.empty()) return std::move(compiled.code);
    if (!options.vert.empty() || !options.frag.empty()) throw gpu::ShaderError(compiled.errors);
    state.shaderError = compiled.errors;
    return render::builtinShaders();
}

// SCENE-NNNN.png beside the scene, the first number not taken: F12 never overwrites.
std::filesystem::path nextScreenshotPath(const std::filesystem::path& scene) {
    for (int n = 1;; ++n) {
        char name[32];
        std::snprintf(name, sizeof name, "-%04d.png", n);
        const std::filesystem::path path = scene.parent_path() / (scene.stem().string() + name);
        std::error_code ec;
        if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec))) return path;
    }
}

// F12: the frame just presented (with the panel, if shown), written beside the scene.
void writeScreenshot(ViewerState& state, const SwapchainCopy& copy, VkFormat format, const std::filesystem::path& scene) {
    const std::filesystem::path path = nextScreenshotPath(scene);
    try {
        io::OutputFile(path).write(render::encodePng(copy.width(), copy.height(), copy.rgba(format)));
        state.note = "screenshot: " + path.string();
        std::fprintf(gInfo, "vkphong view: screenshot written to %s\n", path.string().c_str());
        std::fflush(gInfo);
    } catch (const std::exception& e) {
        state.note = std::string("screenshot failed: ") + e.what();
        std::fprintf(stderr, "vkphong: error: %s\n", e.what());
    }
}

}  // namespace

int runView(const ViewOptions& options) {
    const RenderOptions& ro = options.render;
    std::vector<VkExtent2D> resizes;
    for (const std::string& s : options.resizes) resizes.push_back(parseSize(s));
    const render::ShadingOptions initialShading = shadingFromOptions(ro);  // the panel and keys change the mode
    if (options.screenshot == "-") gInfo = stderr;
    // Checked now, not at exit: a bad path must not cost the user the session.
    const std::optional<io::OutputFile> screenshotFile =
        options.screenshot.empty() ? std::nullopt : std::optional(checkedOutput(options.screenshot, ro));
    ViewerState state(loadSceneWithOverrides(ro), static_cast<uint32_t>(initialShading.mode));
    state.controls.setPanelVisible(!options.noUi);
    render::RendererConfig config;
    config.samples = ro.samples;
    // Built-in shaders are watched too, in the source tree's shaders/ folder.
    render::ShaderFiles shaderFiles(shaderPath(ro.vert, "phong.vert"), shaderPath(ro.frag, "phong.frag"));
    config.shaders = initialShaders(ro, shaderFiles, state);
    config.framesInFlight = Presenter::kFramesInFlight;

    platform::Window window(static_cast<int>(ro.width), static_cast<int>(ro.height), "vkphong");
    gpu::Instance instance({ro.validate || gpu::validationRequestedByEnvironment(),
                            platform::Window::requiredInstanceExtensions()});
    std::vector<uint8_t> screenshot;  // PNG bytes, written once the device is gone
    {
        const platform::Surface surface(instance.get(), window);
        const gpu::Device device(instance, {ro.device, {VK_KHR_SWAPCHAIN_EXTENSION_NAME}, surface.get()});
        Presenter presenter(device, window, surface.get(), !options.noVsync);
        config.extent = presenter.swapchain().extent();
        const VkFormat surfaceFormat = presenter.swapchain().format();
        if (surfaceFormat == VK_FORMAT_B8G8R8A8_UNORM || surfaceFormat == VK_FORMAT_R8G8B8A8_UNORM)
            config.colorFormat = surfaceFormat;  // then the final copy needs no conversion
        render::Renderer renderer(device, config);
        renderer.setScene(state.scene);

        ViewerInput input{&state.camera, &state.controls};
        installInputCallbacks(window, input);
        ImguiLayer ui(instance.get(), device, window, presenter.swapchain());
        input.ui = &ui;
        SwapchainCopy copy(device);

        const std::string surfaceInfo = std::string(platform::formatName(presenter.swapchain().format())) + ", " +
                                        (options.noVsync ? "no vsync" : "FIFO");
        window.setTitle("vkphong: " + ro.scene.filename().string() + " (" + surfaceInfo + ")");
        std::fprintf(gInfo, "vkphong view: surface format %s\n", surfaceInfo.c_str());
        std::fflush(gInfo);
        std::signal(SIGINT, requestStop);
        std::signal(SIGTERM, requestStop);

        FileWatch sceneWatch({ro.scene});
        // Checked every frame: a few stat calls cost microseconds, and edits show up a
        // poll sooner.
        FileWatch shaderWatch(shaderFiles.dependencies(), std::chrono::milliseconds(0));
        uint64_t generation = presenter.generation();
        FrameTimes times;
        int presented = 0;
        scene::MatrixStack stack;

        while (!gStop && !window.shouldClose() && (options.frames == 0 || presented < options.frames)) {
            glfwPollEvents();
            if (sceneWatch.changed() && reloadScene(state, ro)) {
                device.waitIdle();
                renderer.setScene(state.scene);
            }
            if (shaderWatch.changed() || input.pending == scene::KeyAction::ReloadShaders) {
                input.pending = scene::KeyAction::None;
                reloadShaders(state, shaderFiles, shaderWatch, renderer, device);
            }
            const bool shoot = input.pending == scene::KeyAction::Screenshot;
            if (shoot) input.pending = scene::KeyAction::None;
            ui.newFrame();
            const PanelChanges changes = state.controls.panelVisible()
                                             ? drawPanel(state.scene, state.controls,
                                                         {ro.scene.filename().string(), surfaceInfo,
                                                          state.error + (state.error.empty() ? "" : "\n") + state.shaderError,
                                                          times.medianMs, state.note})
                                             : PanelChanges{};
            if (changes.materials) {
                presenter.waitForFrames();  // the material buffer is shared by the frames in flight
                renderer.sceneBuffers().updateMaterials(state.scene.materials);
            }

            const std::optional<Presenter::Frame> frame = presenter.begin();
            if (presenter.generation() != generation) {
                generation = presenter.generation();
                renderer.resize(presenter.swapchain().extent());
                ui.onSwapchainRecreated(presenter.swapchain());
            }
            if (!frame) {
                ui.cancelFrame();
                if (window.framebufferSize().width == 0) glfwWaitEventsTimeout(0.1);  // minimised: sleep, don't spin
                continue;
            }

            const VkExtent2D extent = presenter.swapchain().extent();
            const scene::DrawList draws = scene::traverse(state.scene, state.controls.parameterValues(), stack);
            render::ShadingOptions shading = initialShading;
            shading.mode = static_cast<render::ShadingMode>(state.controls.shading());
            renderer.record(frame->cmd, frame->slot, draws,
                            render::makeFrameUniforms(state.scene, state.camera.camera(),
                                                      float(extent.width) / float(extent.height), shading));
            const VkImage target = presenter.swapchain().images()[frame->image];
            copy.toSwapchain(frame->cmd, renderer.colorImage(), renderer.colorFormat(), target, surfaceFormat, extent);
            ui.record(frame->cmd, frame->image, extent);
            if (!options.screenshot.empty() || shoot) copy.toHost(frame->cmd, target, extent);
            presenter.end(*frame);
            if (shoot) {
                presenter.waitForFrames();  // the copy to the host buffer is done
                writeScreenshot(state, copy, presenter.swapchain().format(), ro.scene);
            }
            ++presented;
            if (options.bench) announcePresent(presented, state);
            state.announcePresent = false;
            times.tick(presented, options.bench);
            if (!resizes.empty() && presented % 10 == 0) {
                const VkExtent2D size = resizes[std::size_t(presented / 10 - 1) % resizes.size()];
                window.setSize(int(size.width), int(size.height));
            }
        }
        device.waitIdle();
        if (options.bench) printFrameTimes(times.all);
        if (!options.screenshot.empty() && presented > 0)
            screenshot = render::encodePng(copy.width(), copy.height(), copy.rgba(presenter.swapchain().format()));
    }
    if (validationFailed(instance)) return kExitFailure;
    if (!screenshot.empty()) screenshotFile->write(screenshot);
    return kExitOk;
}

}  // namespace vkphong::app
