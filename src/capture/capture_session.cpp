#include "capture/capture_session.h"

#include "capture_setup.h"
#include "capture/instrument_outputs.h"
#include "capture/errors.h"
#include "capture/metadata.h"
#include "capture/scene_input.h"

#include "gpu/device.h"
#include "gpu/instance.h"
#include "io/input_file.h"
#include "io/sha256.h"
#include "render/capture.h"
#include "render/capture_ring.h"
#include "render/frame.h"
#include "render/renderer.h"
#include "scene/draw_names.h"
#include "scenefile/transform_check.h"

#include <deque>
#include <mutex>
#include <stdexcept>

namespace vkphong::capture {
namespace {

// Every renderer of a session can feed a stream, so switching between render() and a
// stream never rebuilds one: two frames in flight, as a batch has.
constexpr uint32_t kFramesInFlight = 2;

// The request's options with the session's size, samples and device.
RenderOptions sessionOptions(const RenderOptions& request, const SessionOptions& session) {
    RenderOptions options = request;
    options.width = session.width;
    options.height = session.height;
    options.samples = session.samples;
    options.device = session.device;
    return options;
}

// Whether a renderer made for `a` draws what one made for `b` would (the size is the
// session's): the same shaders, encoding, instruments and start of set 2.
bool sameRenderer(const render::RendererConfig& a, const render::RendererConfig& b) {
    return a.shaders.vertex == b.shaders.vertex && a.shaders.fragment == b.shaders.fragment &&
           a.shaders.vertexInputs == b.shaders.vertexInputs && a.encoding == b.encoding &&
           a.instruments == b.instruments && a.screenShader == b.screenShader && a.noScene == b.noScene &&
           a.plainMaterials == b.plainMaterials &&
           a.user.params == b.user.params && a.user.textures.empty() && b.user.textures.empty();
}

// A frame at its pose, ready to record, and what its metadata says.
struct PreparedPose {
    scene::Pose pose;
    render::ShadingOptions shading;
    render::PreparedFrame frame;
    std::vector<std::string> notes;
};

PreparedPose preparePose(const LoadedScene& loaded, const FrameRequest& request, const FramePose& at, float aspect) {
    PreparedPose p;
    p.notes = applyOverrides(request.options, loaded.scene, at.time, at.values, p.pose);
    for (const std::string& w : scenefile::singularTransformWarnings(loaded.scene, loaded.paths, p.pose.parameters))
        p.notes.push_back(w);
    p.shading = shadingFromOptions(request.options);
    p.frame = render::prepareFrame(loaded.scene, p.pose, aspect, p.shading);
    if (request.instruments) checkIdCapacity(p.frame.draws.size());
    return p;
}

}  // namespace

LoadedScene loadSessionScene(const RenderOptions& options) {
    if (options.scene.empty()) throw UsageError("a scene or model file is required");
    LoadedScene loaded;
    loaded.scene = loadSceneFile(options, &loaded.paths);
    loaded.sha256 = io::sha256HexOfFile(options.scene);  // streamed
    return loaded;
}

struct CaptureSession::State {
    State(const SessionOptions& o)
        : instance({o.validate || gpu::validationRequestedByEnvironment(), {}, {}}),
          device(instance, {o.device, {}}),
          capture(device) {
        render::checkedSampleCount(device, o.samples);  // refused now, not at the first frame
    }

    // The renderer for the request, made anew only when it would draw differently, with
    // `scene` uploaded.
    render::Renderer& rendererFor(const std::shared_ptr<const LoadedScene>& scene, const RenderOptions& options,
                                  bool instruments) {
        render::RendererConfig config = captureRendererConfig(options, scene->scene);
        config.instruments = instruments;
        config.framesInFlight = kFramesInFlight;
        if (!renderer || !sameRenderer(config, rendererConfig)) {
            renderer.reset();
            uploaded.reset();
            renderer = std::make_unique<render::Renderer>(device, config);
            rendererConfig = std::move(config);
        }
        if (uploaded != scene) {
            renderer->setScene(scene->scene);
            uploaded = scene;  // kept: the renderer's buffers are its copy
        }
        return *renderer;
    }

    std::vector<image::PngText> metadata(const LoadedScene& loaded, const FrameRequest& request,
                                         const PreparedPose& p) const {
        return captureMetadata({loaded.sha256, request.commandLine, p.pose.time},
                               scene::posedParameters(loaded.scene, p.pose), p.shading, renderer->encoding(),
                               device.physical());
    }

    void checkValidation() {
        const int messages = instance.validationMessages();
        if (messages == seenMessages) return;
        const int fresh = messages - seenMessages;
        seenMessages = messages;
        throw ValidationFailed(fresh);
    }

    void refuseWhileStreaming() const {
        if (streaming) throw std::logic_error("a frames() stream is running on this renderer: finish or close it first");
    }

    // One frame at a time: render(), probe() and a stream's frames take it, so two Python
    // threads sharing a renderer take turns instead of recording into one command buffer.
    std::mutex busy;
    gpu::Instance instance;
    gpu::Device device;
    render::Capture capture;
    std::unique_ptr<render::Renderer> renderer;
    render::RendererConfig rendererConfig;
    std::shared_ptr<const LoadedScene> uploaded;
    int seenMessages = 0;
    bool streaming = false;
    // The last render(), for probe().
    std::shared_ptr<const LoadedScene> lastScene;
    FrameRequest lastRequest;
    FramePose lastPose;
};

namespace {

const SessionOptions& checkedSize(const SessionOptions& options) {
    if (options.width == 0) throw UsageError({Field::Width, ": must be at least 1"});
    if (options.height == 0) throw UsageError({Field::Height, ": must be at least 1"});
    return options;
}

}  // namespace

CaptureSession::CaptureSession(const SessionOptions& options)
    : options_(checkedSize(options)), state_(std::make_unique<State>(options)) {}

CaptureSession::~CaptureSession() {
    if (state_) state_->device.waitIdle();
}

std::string CaptureSession::deviceName() const { return state_->device.properties().deviceName; }

std::string CaptureSession::driver() const { return driverDescription(state_->device.physical()); }

MemoryFrame CaptureSession::render(std::shared_ptr<const LoadedScene> scene, const FrameRequest& request,
                                   const FramePose& at) {
    State& s = *state_;
    const std::lock_guard lock(s.busy);
    s.refuseWhileStreaming();
    const RenderOptions options = sessionOptions(request.options, options_);
    PreparedPose p = preparePose(*scene, request, at, float(options_.width) / float(options_.height));
    render::Renderer& renderer = s.rendererFor(scene, options, request.instruments);
    s.capture.render(renderer, p.frame.draws, p.frame.uniforms);
    MemoryFrame out;
    const std::span<const uint8_t> pixels = s.capture.readback(renderer);
    out.rgba.assign(pixels.begin(), pixels.end());
    if (request.instruments) {
        const std::span<const glm::uvec2> found = s.capture.readbackInstruments(renderer);
        out.instruments.assign(found.begin(), found.end());
        out.legend = idLegendJson(scene->scene, scene::nodePaths(scene->scene.root), p.frame.draws);
    }
    out.metadata = s.metadata(*scene, request, p);
    out.notes = std::move(p.notes);
    out.near = p.pose.camera.near;
    out.far = p.pose.camera.far;
    s.checkValidation();
    s.lastScene = std::move(scene);
    s.lastRequest = request;
    s.lastPose = at;
    return out;
}

ProbeReport CaptureSession::probe(uint32_t x, uint32_t y) {
    State& s = *state_;
    const std::lock_guard lock(s.busy);
    s.refuseWhileStreaming();
    if (!s.lastScene) throw std::logic_error("nothing rendered yet: probe() reports a pixel of the last render()");
    if (x >= options_.width || y >= options_.height)
        throw UsageError(FieldText{Field::Pixel, " " + std::to_string(x) + "," + std::to_string(y) +
                                                     ": outside the " + std::to_string(options_.width) + "x" +
                                                     std::to_string(options_.height) + " image"});
    const RenderOptions options = sessionOptions(s.lastRequest.options, options_);
    checkProbeOptions(options);
    scene::PosedScene posed{s.lastScene->scene, {}};
    applyOverrides(options, posed.scene, s.lastPose.time, s.lastPose.values, posed.pose);
    ProbeReport report;
    {
        ProbeSession session(s.device, std::move(posed), options);
        report = session.probe(x, y);
    }
    s.checkValidation();
    return report;
}

// --- The stream ----------------------------------------------------------------------------

struct FrameStream::Impl {
    struct InFlight {
        std::size_t index = 0;
        FramePose pose;
        std::vector<image::PngText> metadata;
        std::vector<std::string> notes;
        float near = 0.0f, far = 1.0f;
    };

    Impl(CaptureSession::State& s, const SessionOptions& session, std::shared_ptr<const LoadedScene> loaded,
         const FrameRequest& frameRequest, std::function<FramePose(std::size_t)> poseAt, std::size_t first,
         std::size_t stop)
        : state(s),
          scene(std::move(loaded)),
          request(frameRequest),
          aspect(float(session.width) / float(session.height)),
          frameAt(std::move(poseAt)),
          next(first),
          end(stop),
          renderer(s.rendererFor(scene, sessionOptions(request.options, session), request.instruments)),
          ring(s.device, renderer, kFramesInFlight) {
        state.streaming = true;
    }

    ~Impl() {
        const std::lock_guard lock(state.busy);
        state.device.waitIdle();  // nothing in flight when the ring goes
        state.streaming = false;
    }

    void submit() {
        FramePose at = frameAt(next);
        PreparedPose p = preparePose(*scene, request, at, aspect);
        p.frame.uniforms.frame = static_cast<uint32_t>(next);  // frame.frame: the frame's number, as in a batch
        // The tree is the same in every frame, so are its draws' names: the legend is made once.
        if (request.instruments && legend.empty())
            legend = idLegendJson(scene->scene, scene::nodePaths(scene->scene.root), p.frame.draws);
        inFlight.push_back({next, std::move(at), state.metadata(*scene, request, p), std::move(p.notes),
                            p.pose.camera.near, p.pose.camera.far});
        ring.submit(renderer, p.frame.draws, p.frame.uniforms);
        ++next;
    }

    void fill() {
        while (!ring.full() && next < end) submit();
    }

    std::optional<Frame> take() {
        fill();
        if (ring.empty()) return std::nullopt;
        const std::span<const uint8_t> pixels = ring.collect();
        InFlight info = std::move(inFlight.front());
        inFlight.pop_front();
        Frame frame{info.index, std::move(info.pose), {}};
        frame.frame.rgba.assign(pixels.begin(), pixels.end());
        if (request.instruments) {
            const std::span<const glm::uvec2> found = ring.collectedInstruments();
            frame.frame.instruments.assign(found.begin(), found.end());
            frame.frame.legend = legend;
        }
        frame.frame.metadata = std::move(info.metadata);
        frame.frame.notes = std::move(info.notes);
        frame.frame.near = info.near;
        frame.frame.far = info.far;
        fill();  // the next frame renders while the caller holds this one
        state.checkValidation();
        return frame;
    }

    CaptureSession::State& state;
    std::shared_ptr<const LoadedScene> scene;
    FrameRequest request;
    float aspect;
    std::function<FramePose(std::size_t)> frameAt;
    std::size_t next, end;
    render::Renderer& renderer;
    render::CaptureRing ring;
    std::deque<InFlight> inFlight;
    std::string legend;
};

FrameStream::FrameStream(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
FrameStream::~FrameStream() = default;

std::optional<FrameStream::Frame> FrameStream::next() {
    const std::lock_guard lock(impl_->state.busy);
    return impl_->take();
}

std::unique_ptr<FrameStream> CaptureSession::stream(std::shared_ptr<const LoadedScene> scene,
                                                    const FrameRequest& request,
                                                    std::function<FramePose(std::size_t)> frameAt, std::size_t first,
                                                    std::size_t end) {
    const std::lock_guard lock(state_->busy);
    state_->refuseWhileStreaming();
    return std::unique_ptr<FrameStream>(new FrameStream(
        std::make_unique<FrameStream::Impl>(*state_, options_, std::move(scene), request, std::move(frameAt), first, end)));
}

}  // namespace vkphong::capture
