// The window-side program: a scene in a window, redrawn every frame with an orbit
// camera, joint keys and sliders, shading modes, and reloads of the scene and shader
// files when they change on disk. One method per frame and per reload kind; the GPU is
// waited on only through waitForGpu().
#pragma once

#include "viewer/animation_clock.h"
#include "viewer/file_watch.h"
#include "viewer/frame_composer.h"
#include "viewer/frame_times.h"
#include "viewer/imgui_layer.h"
#include "viewer/input.h"
#include "viewer/presenter.h"
#include "viewer/pixel_printer.h"
#include "viewer/view_state.h"
#include "viewer/instrument_panel.h"
#include "viewer/instrument_view.h"

#include "gpu/device.h"
#include "gpu/instance.h"
#include "platform/window.h"
#include "image/png_file.h"
#include "render/renderer.h"
#include "glsl/user_values.h"
#include "render/frame.h"
#include "render/shader_files.h"
#include "render/shading.h"
#include "viewer/controls.h"
#include "viewer/orbit_camera.h"
#include "scene/pose.h"
#include "scene/scene.h"

#include <glm/vec4.hpp>

#include <cstdio>
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vkphong::viewer {

struct ViewerConfig {
    std::filesystem::path scenePath;          // watched with the files it reads; F12 screenshots go beside it
    std::function<scene::PosedScene()> loadScene;  // with the command's overrides' pose; throws on bad input
    // Compiled, checked and watched. Custom ones failing their first compile is bad
    // input; built-in ones failing (a broken edit, a missing source tree) fall back to
    // the SPIR-V built into the binary.
    render::ShaderPaths shaders = render::shaderPaths();
    // The playground's full-screen pass (docs/shaders.md): --post over the lit image, or with
    // noScene the --frag shader as the whole image. Compiled, checked and watched the same way.
    std::optional<render::ShaderPaths> screenShaders;
    bool noScene = false;
    // The shaders' set 2 from the command line (--uniform, --texture), for what they
    // declare: throws for a --uniform or --texture they lack, or a sampler nothing binds.
    struct Playground {
        glsl::UserInputs user;                   // with ranges from the scene's parameters
        glsl::UserValues values;                 // the defaults, then --uniform
        render::UserSetContents textures;        // its params unused: values give them
        std::vector<std::filesystem::path> files;  // the images, watched
    };
    std::function<Playground(const glsl::UserInputs&, std::span<const scene::Parameter>)> playground;
    render::ShadingOptions shading;
    // --color; none: the first scene's (docs/scene_format.md, "Colour encoding"), linear
    // with no scene. Fixed for the viewer's life: a reload that changes "color" is told
    // it takes a restart.
    std::optional<scene::ColorEncoding> color;
    uint32_t samples = 1;
    std::string device;  // --device
    int frames = 0;      // quit after this many presented frames (0: until closed)
    bool showPanel = true, vsync = true, bench = false;
    bool keepLastFrame = false;      // --screenshot: read back every frame, keep the last
    std::vector<VkExtent2D> resizes;  // test hook: window sizes, one every 10 frames
    int reportEvery = 0;              // bench hook: "frame N, resident R KiB" every N frames
    float time = 0.0f;                // --time: where the animation clock starts (paused)
    std::FILE* info = stdout;         // progress lines ("surface format ...", "reloaded ...")
    // The instruments at the start (docs/instruments.md): --view, --draws K (draw
    // stepping's first k draws), --probe X,Y (as a click there on the first frames).
    ViewMode view = ViewMode::Color;
    std::optional<std::size_t> draws;
    std::optional<glm::uvec2> probe;
    std::optional<std::uint32_t> selectNode;  // --select PATH: that node's preorder index, selected in the tree
    // The provenance tEXt chunks of a screenshot (docs/cli.md, "Additions"), from what is on
    // screen: the parameters' values, the shading, the animation time, the device. Unset:
    // screenshots carry none.
    using Metadata = std::function<std::vector<image::PngText>(
        const std::vector<scene::Parameter>&, const render::ShadingOptions&, scene::ColorEncoding, float time,
        VkPhysicalDevice)>;
    Metadata metadata;
};

class Viewer {
public:
    // Loads nothing itself: `posed` is the first scene, already loaded (so a bad scene is
    // refused before any window opens), and the pose it starts at. `window` and
    // `instance` outlive the viewer.
    Viewer(const gpu::Instance& instance, platform::Window& window, ViewerConfig config, scene::PosedScene posed);
    ~Viewer();
    Viewer(const Viewer&) = delete;
    Viewer& operator=(const Viewer&) = delete;

    // Until the window closes, SIGINT/SIGTERM, or `frames` presented frames.
    void run();
    // With keepLastFrame: the last presented frame as a PNG (empty if none was).
    std::vector<uint8_t> lastFramePng() const;

private:
    render::RendererConfig rendererConfig();
    scene::ColorEncoding encoding() const;  // --color, else the scene's
    void frame();
    void reloadScene();
    void reloadShaders();
    std::vector<std::filesystem::path> shaderDependencies() const;  // both pairs' files
    // The shaders' set 2 for `user`: the values kept where members stay (or the command's
    // at the start), the images read anew. Throws as ViewerConfig::playground does.
    render::UserSetContents adoptPlayground(const glsl::UserInputs& user, bool start);
    void reloadTextures();
    std::string swapShaders(const render::ShaderFiles::Compiled& scene, const render::ShaderFiles::Compiled* screen);
    glm::vec4 mouse() const;
    void warnIgnoredModes(const render::ShadingOptions& shading);  // once per set of ignored modes
    void printPixel(const render::PreparedFrame& frame);  // the shaders' printf at the cursor
    void renewPrinter();  // what it draws changed: made anew, and tried again after a failure  // frame.mouse: the cursor in pixels, z 1 while the left button is down
    bool takeRequest(Request request);  // true, once, if a key asked for it
    void onSwapchainRecreated();
    void recordAndPresent(const Presenter::Frame& frame, bool screenshot);
    // The renderer's record and the composer's: the frame into the swapchain image.
    void recordFrame(const Presenter::Frame& frame, const render::PreparedFrame& prepared,
                     const InstrumentOverlay& overlay, bool screenshot);
    // The instruments (viewer_instruments.cpp): whether the renderer may have them (the
    // built-in shaders and a scene), the image to present after the views and outlines,
    // the pixel's pick and probe recorded after the frame, their results once it is done.
    bool instrumentsAllowed() const;
    void takeProbeRequest();
    InstrumentOverlay overlayFor(const render::PreparedFrame& frame);
    // `overlay` (overlayFor) is what the frame shows of the instruments; empty: the lit image.
    std::pair<VkImage, VkFormat> recordInstruments(const Presenter::Frame& frame, const render::PreparedFrame& prepared,
                                                   const InstrumentOverlay& overlay);
    void finishInstruments(const render::PreparedFrame& prepared);
    void reportProbe(ProbeReport report);
    void drawInstrumentPanel();
    scene::Pose pose() const;  // what is on screen: the sliders, the clock, the orbit camera
    void writeScreenshot();
    std::vector<uint8_t> screenshotPng() const;  // the frame just presented
    void waitForGpu();

    ViewerConfig config_;
    platform::Window& window_;
    scene::Scene scene_;
    viewer::Controls controls_;
    ViewState view_;
    AnimationClock clock_;
    std::chrono::steady_clock::time_point lastFrame_ = std::chrono::steady_clock::now();
    viewer::OrbitCamera camera_;
    std::string sceneError_, shaderError_, note_;
    bool announcePresent_ = false;  // --bench: stamp the next present (reload latency)

    render::ShaderFiles shaderFiles_;
    std::optional<render::ShaderFiles> screenFiles_;
    glsl::UserInputs user_;         // what the shaders on screen let their user set
    glsl::UserValues userValues_;   // the Params values: --uniform, then the sliders
    std::vector<std::filesystem::path> textureFiles_;  // the --texture images
    std::string lastIgnored_;  // the modes last warned about (warnIgnoredModes)
    // debugPrintfEXT at the cursor (pixel_printer.h): what the window's renderer was made
    // with, kept in step, for a printer made anew when it is stale.
    render::RendererConfig printerConfig_;
    platform::Surface surface_;
    gpu::Device device_;
    Presenter presenter_;
    std::string surfaceInfo_;
    render::Renderer renderer_;
    Input input_;
    ImguiLayer ui_;
    FrameComposer composer_;
    FileWatch sceneWatch_, shaderWatch_, textureWatch_;
    std::unique_ptr<PixelPrinter> printer_;
    bool printerStale_ = true;    // made anew before its next print
    bool printerFailed_ = false;  // could not be made or print: not tried until renewed
    std::optional<render::Pixel> printedPixel_;
    std::vector<std::string> printed_;  // its last lines, shown in the panel
    FrameTimes times_;
    std::optional<InstrumentView> instrumentView_;  // with the renderer's instruments
    InstrumentPanel instrumentPanel_;
    std::vector<std::string> nodePaths_;  // scene::nodePaths of scene_
    scene::DrawList lastDraws_;           // the last frame's whole list, for the panel
    std::optional<glm::uvec2> pickPending_;  // clicked: its instrument texel read this frame
    struct PendingProbe {
        glm::uvec2 pixel;
        render::ProbeTarget target;
        scene::DrawNames names;
    };
    std::optional<PendingProbe> probePending_;  // picked: probed this frame
    bool depthAnnounced_ = false;               // "depth view: ..." said for this spell of it
    uint64_t generation_ = 0;
    int presented_ = 0;
};

}  // namespace vkphong::viewer
