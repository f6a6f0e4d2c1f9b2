#include "viewer/viewer.h"

#include "heap_policy.h"
#include "light_marker_layer.h"
#include "panel.h"
#include "view_message.h"

#include "glsl/glsl_compiler.h"
#include "glsl/user_values.h"
#include "io/output_file.h"
#include "render/frame.h"
#include "image/png_file.h"
#include "scene/draw_names.h"
#include "viewer/tree_text.h"
#include "scene/pose.h"

#include <chrono>
#include <csignal>
#include <unistd.h>

namespace vkphong::viewer {
namespace {

// SIGINT/SIGTERM end the loop like closing the window, so --screenshot is still written.
volatile std::sig_atomic_t gStop = 0;
void requestStop(int) { gStop = 1; }

// Realtime clock in microseconds: comparable with file modification times (bench/).
long long realtimeMicros() {
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
        .count();
}

// SCENE-NNNN.png beside the scene, the first number not taken: F12 never overwrites.
std::filesystem::path nextScreenshotPath(const std::filesystem::path& scene) {
    for (int n = 1;; ++n) {
        char suffix[32];
        std::snprintf(suffix, sizeof suffix, "-%04d.png", n);
        const std::filesystem::path path = scene.parent_path() / (scene.stem().string() + suffix);
        std::error_code ec;
        if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec))) return path;
    }
}

// The process's resident set (the second field of /proc/self/statm, in pages).
long residentKiB() {
    std::FILE* statm = std::fopen("/proc/self/statm", "r");
    long pages = 0, resident = 0;
    if (statm) {
        if (std::fscanf(statm, "%ld %ld", &pages, &resident) != 2) resident = 0;
        std::fclose(statm);
    }
    return resident * (::sysconf(_SC_PAGESIZE) / 1024);
}

// The scene file and every file it read (OBJ meshes; imported models' .gltf, .bin and
// images; a model viewed alone and its files): an edit to any reloads the scene.
// After a failed reload the last good scene's list stays, so fixing the file is seen.
std::vector<std::filesystem::path> watchedSceneFiles(const std::filesystem::path& file, const scene::Scene& scene) {
    std::vector<std::filesystem::path> files{file};
    for (const std::filesystem::path& input : scene.inputFiles)
        if (input != file) files.push_back(input);
    return files;
}

// docs/shaders.md, "Warnings": "shading phong, term diffuse", what the fragment shader ignores.
std::string ignoredModes(const glsl::UserInputs& fragment, const render::ShadingOptions& shading) {
    using Which = render::IgnoredChoice::Which;
    std::string list;
    for (const render::IgnoredChoice& c :
         render::ignoredChoices(shading, fragment.readsShading, fragment.readsInterpolation, fragment.readsTerm)) {
        const char* what = c.which == Which::Mode ? "shading " : c.which == Which::Interpolation ? "interpolation " : "term ";
        list += (list.empty() ? "" : ", ") + std::string(what) + c.value;
    }
    return list;
}

std::string surfaceDescription(const platform::Swapchain& swapchain, bool vsync) {
    return std::string(platform::formatName(swapchain.format())) + ", " + (vsync ? "FIFO" : "no vsync");
}

}  // namespace

Viewer::Viewer(const gpu::Instance& instance, platform::Window& window, ViewerConfig config, scene::PosedScene posed)
    : config_(std::move(config)),
      window_(window),
      scene_(std::move(posed.scene)),
      controls_(scene_, posed.pose),
      view_{config_.shading.mode, config_.shading.term, config_.view, config_.draws, 0, config_.showPanel, false, 0},
      clock_(config_.time),
      camera_(posed.pose.camera),
      shaderFiles_(config_.shaders),
      screenFiles_(config_.screenShaders ? std::optional<render::ShaderFiles>(*config_.screenShaders) : std::nullopt),
      surface_(instance.get(), window),
      device_(instance, {config_.device, {VK_KHR_SWAPCHAIN_EXTENSION_NAME}, surface_.get()}),
      presenter_(device_, window, surface_.get(), config_.vsync),
      surfaceInfo_(surfaceDescription(presenter_.swapchain(), config_.vsync)),
      renderer_(device_, rendererConfig()),
      input_{&camera_, &controls_, &view_},
      ui_(instance.get(), device_, window, presenter_.swapchain()),
      composer_(device_),
      sceneWatch_(watchedSceneFiles(config_.scenePath, scene_)),
      // Checked every frame: a few stat calls cost microseconds, and edits show up a
      // poll sooner. The first compile (rendererConfig) has listed every include.
      shaderWatch_(shaderDependencies(), std::chrono::milliseconds(0)),
      textureWatch_(textureFiles_),
      times_(config_.bench),
      generation_(presenter_.generation()) {
    // Before the first resize frees an image (heap_policy.h): resident memory then stays
    // flat over any number of resizes.
    keepLargeAllocationsMapped();
    renderer_.setScene(scene_);
    nodePaths_ = scene::nodePaths(scene_.root);
    instrumentPanel_.available = renderer_.hasInstruments();
    instrumentPanel_.openInstruments = config_.view != ViewMode::Color || config_.draws.has_value();
    if (config_.selectNode)
        if (std::optional<std::vector<std::size_t>> path = childPathOf(scene_.root, *config_.selectNode)) {
            instrumentPanel_.selection = TreeSelection{*config_.selectNode, std::move(*path)};
            instrumentPanel_.openTree = true;
        }
    if (config_.noScene) clock_.togglePlaying();  // a shader alone: its clock runs from the start
    installInputCallbacks(window, input_);
    input_.ui = &ui_;
    window.setTitle("vkphong: " + config_.scenePath.filename().string() + " (" + surfaceInfo_ + ")");
    viewMessage(config_.info, "surface format %s", surfaceInfo_.c_str());
}

Viewer::~Viewer() { waitForGpu(); }

scene::ColorEncoding Viewer::encoding() const {
    return config_.color.value_or(config_.noScene ? scene::ColorEncoding::Linear : scene_.color);
}

// The first shaders are compiled through shaderFiles_ so that its dependencies (every
// include) are known before the first frame. Custom shaders that fail are bad input;
// built-in ones whose source is missing or broken fall back to the SPIR-V built into
// the binary, with the error shown.
render::RendererConfig Viewer::rendererConfig() {
    render::RendererConfig config;
    config.samples = config_.samples;
    config.framesInFlight = Presenter::kFramesInFlight;
    config.extent = presenter_.swapchain().extent();
    config.encoding = encoding();
    const VkFormat format = presenter_.swapchain().format();
    if (format == VK_FORMAT_B8G8R8A8_UNORM || format == VK_FORMAT_R8G8B8A8_UNORM)
        config.colorFormat = format;  // then the final copy needs no conversion
    render::ShaderFiles::Compiled compiled = shaderFiles_.compile();
    if (compiled.errors.empty()) {
        config.shaders = std::move(compiled.code);
    } else {
        if (config_.shaders.custom) throw glsl::ShaderError(compiled.errors);
        shaderError_ = compiled.errors;
    }
    config.noScene = config_.noScene;
    glsl::UserInputs user = compiled.user;
    if (screenFiles_) {  // always the user's: failing its first compile is bad input
        render::ShaderFiles::Compiled screen = screenFiles_->compile();
        if (screen.errors.empty()) screen.errors = glsl::errorLines(glsl::mergeUserInputs(user, screen.user, config_.screenShaders->fragment.string()));
        if (!screen.errors.empty()) throw glsl::ShaderError(screen.errors);
        config.screenShader = std::move(screen.code.fragment);
    }
    config.user = adoptPlayground(user, true);
    printerConfig_ = config;
    config.instruments = instrumentsAllowed();
    return config;
}

render::UserSetContents Viewer::adoptPlayground(const glsl::UserInputs& user, bool start) {
    if (!config_.playground) return {};
    ViewerConfig::Playground playground = config_.playground(user, scene_.parameters);
    if (start) userValues_ = std::move(playground.values);
    else userValues_.adopt(playground.user);  // a member that stays keeps its slider's value
    user_ = user;
    textureFiles_ = std::move(playground.files);
    for (const glsl::UserMember& m : user.members)
        if (!m.live) viewMessage(config_.info, "uniform %s is optimised away: main() never reads it", m.name.c_str());
    return {userValues_.bytes(), std::move(playground.textures.textures)};
}

// An edited --texture image: read again, the last good one kept if it cannot be.
void Viewer::reloadTextures() {
    try {
        render::UserSetContents contents = adoptPlayground(user_, false);
        textureWatch_.watch(textureFiles_);
        waitForGpu();
        for (const render::UserTexture& t : contents.textures) renderer_.userSet().setTexture(t.binding, t.image);
        printerConfig_.user = std::move(contents);
        renewPrinter();
        shaderError_.clear();
        viewMessage(config_.info, "textures reloaded");
    } catch (const std::exception& e) {
        shaderError_ = e.what();
        std::fprintf(stderr, "vkphong: error: %s (keeping the last good images)\n", e.what());
    }
}

std::vector<std::filesystem::path> Viewer::shaderDependencies() const {
    std::vector<std::filesystem::path> files = shaderFiles_.dependencies();
    if (screenFiles_) files.insert(files.end(), screenFiles_->dependencies().begin(), screenFiles_->dependencies().end());
    return files;
}

void Viewer::renewPrinter() {
    printerStale_ = true;
    printerFailed_ = false;
}

// At most once per 30 frames for a still cursor (the clock may move what it prints),
// at once when it moves or the printer was made anew.
void Viewer::printPixel(const render::PreparedFrame& frame) {
    if (printerFailed_ || !configPrints(printerConfig_)) return;
    const VkExtent2D extent = printerConfig_.extent;
    const render::Pixel pixel{std::min(uint32_t(std::max(input_.lastX, 0.0)), extent.width - 1),
                              std::min(uint32_t(std::max(input_.lastY, 0.0)), extent.height - 1)};
    const bool moved = !printedPixel_ || printedPixel_->x != pixel.x || printedPixel_->y != pixel.y;
    if (!printerStale_ && !moved && presented_ % 30 != 0) return;
    try {
        if (printerStale_) {
            printer_.reset();  // its device first: one printf device at a time
            printer_ = std::make_unique<PixelPrinter>(config_.device, printerConfig_, scene_);
            printerStale_ = false;
        }
        std::vector<std::string> lines = printer_->print(frame.draws, frame.uniforms, userValues_.bytes(), pixel);
        for (std::string& line : lines)
            if (line.starts_with("vkphong: ")) line.erase(0, 9);  // viewMessage adds "vkphong view: "
        if (lines.empty()) lines.push_back("printf (" + std::to_string(pixel.x) + "," + std::to_string(pixel.y) + "): nothing printed");
        if (lines != printed_)
            for (const std::string& line : lines) viewMessage(config_.info, "%s", line.c_str());
        printed_ = std::move(lines);
    } catch (const std::exception& e) {
        printed_ = {std::string("printf: ") + e.what()};
        printerFailed_ = true;  // said once: tried again after the next reload or resize
    }
    printedPixel_ = pixel;
}

void Viewer::warnIgnoredModes(const render::ShadingOptions& shading) {
    if (!config_.shaders.custom || config_.noScene) return;
    const std::string ignored = ignoredModes(user_, shading);
    if (ignored.empty() || ignored == lastIgnored_) return;
    lastIgnored_ = ignored;
    note_ = config_.shaders.fragment.filename().string() + " never reads " + ignored;
    viewMessage(config_.info, "warning: %s never reads %s", config_.shaders.fragment.string().c_str(), ignored.c_str());
}

glm::vec4 Viewer::mouse() const {
    return {float(input_.lastX), float(input_.lastY), input_.rotating ? 1.0f : 0.0f, 0.0f};
}

void Viewer::run() {
    std::signal(SIGINT, requestStop);
    std::signal(SIGTERM, requestStop);
    while (!gStop && !window_.shouldClose() && (config_.frames == 0 || presented_ < config_.frames)) frame();
    waitForGpu();
    times_.print(config_.info);
}

void Viewer::frame() {
    window_.pollEvents();
    const bool reloadAsked = takeRequest(Request::ReloadShaders), screenshot = takeRequest(Request::Screenshot);
    if (sceneWatch_.changed()) reloadScene();
    if (takeRequest(Request::FrameAll)) {
        // At the aspect of the image drawn, which is the swapchain's.
        const VkExtent2D extent = presenter_.swapchain().extent();
        frameAll(camera_, scene_, controls_.parameterValues(), float(extent.width) / float(extent.height));
    }
    if (shaderWatch_.changed() || reloadAsked) reloadShaders();
    if (textureWatch_.changed()) reloadTextures();
    if (takeRequest(Request::TogglePlay)) clock_.togglePlaying();
    takeProbeRequest();
    const auto now = std::chrono::steady_clock::now();
    clock_.advance(std::chrono::duration<float>(now - lastFrame_).count(), scene_, controls_);
    lastFrame_ = now;

    if (view_.panelVisible) ui_.newFrame();
    else ui_.idle();
    const PanelChanges changes =
        view_.panelVisible ? drawPanel(scene_, controls_, view_, clock_, userValues_,
                                       {config_.scenePath.filename().string(), surfaceInfo_,
                                        sceneError_ + (sceneError_.empty() ? "" : "\n") + shaderError_,
                                        times_.recentMedianMs(), note_ + (note_.empty() ? "" : "\n") + glsl::errorLines(printed_),
                                        cameraSummary(camera_.camera())},
                                       [this] { drawInstrumentPanel(); })
                           : PanelChanges{};
    if (changes.materials) {
        waitForGpu();  // the material buffer is shared by the frames in flight
        renderer_.updateMaterials(scene_.materials);
    }

    const std::optional<Presenter::Frame> frame = presenter_.begin();
    if (presenter_.generation() != generation_) onSwapchainRecreated();
    if (!frame) {
        ui_.cancelFrame();
        if (window_.framebufferSize().width == 0) window_.waitEvents(0.1);  // minimised: sleep, don't spin
        return;
    }
    recordAndPresent(*frame, screenshot);
    if (screenshot) writeScreenshot();
    if (!config_.resizes.empty() && presented_ % 10 == 0) {
        const VkExtent2D size = config_.resizes[std::size_t(presented_ / 10 - 1) % config_.resizes.size()];
        window_.setSize(int(size.width), int(size.height));
    }
}

void Viewer::recordAndPresent(const Presenter::Frame& frame, bool screenshot) {
    const VkExtent2D extent = presenter_.swapchain().extent();
    render::ShadingOptions shading = config_.shading;
    shading.mode = view_.shading;
    shading.term = view_.term;
    render::PreparedFrame prepared =
        render::prepareFrame(scene_, pose(), float(extent.width) / float(extent.height), shading);
    // Draw stepping: the first k draws are exactly a scene of only those draws.
    view_.drawCount = prepared.draws.size();
    if (view_.panelVisible) lastDraws_ = prepared.draws;
    if (view_.drawLimit && *view_.drawLimit < prepared.draws.size()) prepared.draws.resize(*view_.drawLimit);
    prepared.uniforms.frame = static_cast<uint32_t>(presented_);
    warnIgnoredModes(shading);
    printPixel(prepared);
    renderer_.userSet().setParams(userValues_.bytes());  // the sliders' values, this frame on
    prepared.uniforms.mouse = mouse();
    // The instrument pass only for the frames that read it (Renderer::setInstrumentPass).
    const InstrumentOverlay overlay = renderer_.hasInstruments() ? overlayFor(prepared) : InstrumentOverlay{};
    renderer_.setInstrumentPass(pickPending_ || probePending_ || !overlay.empty());
    recordFrame(frame, prepared, overlay, screenshot);
    presenter_.end(frame);
    finishInstruments(prepared);
    ++presented_;
    if (config_.bench && presented_ == 1)
        viewMessage(config_.info, "first frame presented at %lld us", realtimeMicros());
    if (config_.bench && announcePresent_)
        viewMessage(config_.info, "new shaders presented at %lld us", realtimeMicros());
    announcePresent_ = false;
    times_.tick(presented_);
    if (config_.reportEvery > 0 && presented_ % config_.reportEvery == 0)
        viewMessage(config_.info, "frame %d, resident %ld KiB", presented_, residentKiB());
}

// Straight into the swapchain image when nothing but the window reads the frame (an
// instrument view reads the renderer's image) and the formats agree (an srgb scene's
// target is the SRGB twin of the UNORM surface): no copy then (docs/performance.md).
void Viewer::recordFrame(const Presenter::Frame& frame, const render::PreparedFrame& prepared,
                         const InstrumentOverlay& overlay, bool screenshot) {
    const platform::Swapchain& swapchain = presenter_.swapchain();
    const ComposeTarget target{swapchain.images()[frame.image], frame.image, swapchain.format(), swapchain.extent()};
    const render::Renderer::ColorTarget image{target.image, swapchain.views()[frame.image].get(), target.format,
                                              target.extent};
    const bool straight = overlay.empty() && renderer_.canRecordInto(image);
    if (straight) renderer_.recordInto(frame.cmd, frame.slot, prepared.draws, prepared.uniforms, image);
    else renderer_.record(frame.cmd, frame.slot, prepared.draws, prepared.uniforms);
    // Into the UI layer's draw lists: never in what the viewer shows without the panel.
    if (view_.panelVisible && view_.lightMarkers)
        drawLightMarkers(prepared.lights, prepared.uniforms.view, prepared.uniforms.projection, camera_.camera());
    const auto [shown, shownFormat] = recordInstruments(frame, prepared, overlay);
    ImguiLayer* ui = view_.panelVisible ? &ui_ : nullptr;
    const bool readback = config_.keepLastFrame || screenshot;
    if (straight) composer_.recordDrawn(frame.cmd, target, ui, readback);
    else composer_.record(frame.cmd, shown, shownFormat, target, ui, readback);
}

scene::Pose Viewer::pose() const { return {controls_.parameterValues(), clock_.time(), camera_.camera()}; }

bool Viewer::takeRequest(Request request) { return std::erase(input_.requests, request) > 0; }

void Viewer::onSwapchainRecreated() {
    generation_ = presenter_.generation();
    renderer_.resize(presenter_.swapchain().extent());  // the presenter has waited for the device
    printerConfig_.extent = presenter_.swapchain().extent();
    renewPrinter();
    ui_.onSwapchainRecreated(presenter_.swapchain());
}

// After a change on disk; the last good scene stays on failure.
void Viewer::reloadScene() {
    try {
        scene::PosedScene next = config_.loadScene();
        const std::size_t selected = view_.selectedJoint;
        const std::string selectedName =
            selected < controls_.parameters().size() ? controls_.parameters()[selected].name : "";
        controls_.adoptScene(next.scene, next.pose);
        keepSelection(view_, controls_, selectedName);
        waitForGpu();
        scene_ = std::move(next.scene);
        if (encoding() != renderer_.encoding())
            std::fprintf(stderr, "vkphong: warning: %s: the colour encoding is now %s: shown as %s until a restart\n",
                         config_.scenePath.string().c_str(), scene::colorEncodingName(encoding()),
                         scene::colorEncodingName(renderer_.encoding()));
        renderer_.setScene(scene_);
        nodePaths_ = scene::nodePaths(scene_.root);
        instrumentPanel_.selection.reset();  // the tree may have changed
        renewPrinter();
        sceneWatch_.watch(watchedSceneFiles(config_.scenePath, scene_));  // the OBJs may have changed
        sceneError_.clear();
        viewMessage(config_.info, "reloaded %s", config_.scenePath.string().c_str());
    } catch (const std::exception& e) {
        sceneError_ = e.what();
        std::fprintf(stderr, "vkphong: error: %s (keeping the last good scene)\n", e.what());
    }
}

// After an edit (or F5); the last good shaders stay on failure.
void Viewer::reloadShaders() {
    render::ShaderFiles::Compiled compiled = shaderFiles_.compile();
    std::optional<render::ShaderFiles::Compiled> screen;
    if (screenFiles_) screen = screenFiles_->compile();
    shaderWatch_.watch(shaderDependencies());  // includes may have changed
    std::string errors = compiled.errors;
    if (screen && !screen->errors.empty()) errors += (errors.empty() ? "" : "\n") + screen->errors;
    if (errors.empty()) errors = swapShaders(compiled, screen ? &*screen : nullptr);
    if (!errors.empty()) {
        shaderError_ = errors;
        std::fprintf(stderr, "vkphong: error: %s\n(keeping the last good shaders)\n", errors.c_str());
        return;
    }
    shaderError_.clear();
    announcePresent_ = true;
    viewMessage(config_.info, "shaders reloaded");
}

// Both pairs compiled: their set 2 checked against the command line, then both swapped
// in, or neither; the error otherwise.
std::string Viewer::swapShaders(const render::ShaderFiles::Compiled& scene, const render::ShaderFiles::Compiled* screen) {
    glsl::UserInputs user = scene.user;
    if (screen) {
        const std::vector<std::string> conflicts =
            glsl::mergeUserInputs(user, screen->user, config_.screenShaders->fragment.string());
        if (!conflicts.empty()) return glsl::errorLines(conflicts);
    }
    render::UserSetContents contents;
    try {
        contents = adoptPlayground(user, false);
    } catch (const std::exception& e) {
        return e.what();
    }
    waitForGpu();
    try {
        renderer_.setShaders(scene.code);
        if (screen) renderer_.setScreenShader(screen->code.fragment);
    } catch (const std::exception& e) {
        return config_.shaders.fragment.string() + ": the pipeline could not be built: " + e.what();
    }
    for (const render::UserTexture& t : contents.textures) renderer_.userSet().setTexture(t.binding, t.image);
    textureWatch_.watch(textureFiles_);
    printerConfig_.shaders = scene.code;
    if (screen) printerConfig_.screenShader = screen->code.fragment;
    printerConfig_.user = std::move(contents);
    renewPrinter();
    return {};
}

// F12: the frame just presented (with the panel, if shown), written beside the scene.
void Viewer::writeScreenshot() {
    waitForGpu();  // the copy to the host buffer is done
    const std::filesystem::path path = nextScreenshotPath(config_.scenePath);
    try {
        io::OutputFile(path).write(screenshotPng());
        note_ = "screenshot: " + path.string();
        viewMessage(config_.info, "screenshot written to %s", path.string().c_str());
    } catch (const std::exception& e) {
        note_ = std::string("screenshot failed: ") + e.what();
        std::fprintf(stderr, "vkphong: error: %s\n", e.what());
    }
}

std::vector<uint8_t> Viewer::lastFramePng() const {
    if (!config_.keepLastFrame || presented_ == 0) return {};
    return screenshotPng();
}

std::vector<uint8_t> Viewer::screenshotPng() const {
    std::vector<image::PngText> text;
    if (config_.metadata) {
        render::ShadingOptions shading = config_.shading;
        shading.mode = view_.shading;
        shading.term = view_.term;
        text = config_.metadata(scene::posedParameters(scene_, pose()), shading, renderer_.encoding(), clock_.time(),
                                device_.physical());
    }
    return image::encodePng(composer_.width(), composer_.height(), composer_.rgba(presenter_.swapchain().format()),
                             text);
}

void Viewer::waitForGpu() { presenter_.waitIdle(); }

}  // namespace vkphong::viewer
