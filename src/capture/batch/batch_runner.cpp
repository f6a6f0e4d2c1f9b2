#include "batch/batch_runner.h"

#include "batch/batch_progress.h"
#include "capture_gpu.h"
#include "capture_setup.h"
#include "capture/errors.h"
#include "batch/frame_encoders.h"
#include "batch/interruption.h"
#include "batch/manifest_file.h"
#include "capture/metadata.h"
#include "capture/output_check.h"
#include "capture/scene_input.h"
#include "timings.h"

#include "capture/batch/batch_error.h"
#include "image/complete_png.h"
#include "capture/batch/frame_plan.h"
#include "capture/batch/output_pattern.h"
#include "capture/batch/shard.h"
#include "gpu/device.h"
#include "gpu/instance.h"
#include "io/input_record.h"
#include "io/sha256.h"
#include "render/capture_ring.h"
#include "render/frame.h"
#include "render/renderer.h"
#include "scene/draw_names.h"
#include "scene/pose.h"
#include "scenefile/transform_check.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string_view>
#include <thread>
#include <unistd.h>

namespace vkphong::capture {
namespace {

constexpr uint32_t kFramesInFlight = 2;

// --- What the batch is, checked before any Vulkan object exists ---------------------

batch::BatchRequest batchRequest(const CaptureOptions& options) {
    const BatchOptions& b = options.batch;
    batch::BatchRequest request;
    if (!b.frames.empty()) request.frames = batch::parseFrameRange(b.frames);
    if (b.fps) request.fps = *b.fps;
    for (const std::string& text : b.sweeps) request.sweeps.push_back(batch::parseSweep(text));
    request.params = b.params;
    request.time = options.render.time;
    return request;
}

std::vector<std::string> parameterNames(const scene::Scene& scene) {
    std::vector<std::string> names;
    for (const scene::Parameter& parameter : scene.parameters) names.push_back(parameter.name);
    return names;
}

batch::IndexRange shardFrames(const BatchOptions& b, std::size_t total) {
    std::optional<batch::Shard> shard;
    if (!b.shard.empty()) shard = batch::parseShard(b.shard);
    else shard = batch::shardFromEnvironment([](const char* name) { return std::getenv(name); }, b.shardCount);
    return batch::shardRange(shard.value_or(batch::Shard{}), total);
}

// The frames' files: a pattern, or raw frames on stdout; the depth and ID images'
// patterns when asked for.
struct Outputs {
    std::optional<batch::OutputPattern> pattern;
    std::optional<io::OutputFile> raw;  // "-"
    std::optional<batch::OutputPattern> depth, ids;

    std::string name(std::size_t index) const { return pattern ? pattern->path(index) : std::string("-"); }
    std::string depthName(std::size_t index) const { return depth ? depth->path(index) : std::string(); }
    std::string idsName(std::size_t index) const { return ids ? ids->path(index) : std::string(); }
    // Every file frame `index` writes.
    std::vector<std::string> names(std::size_t index) const {
        std::vector<std::string> all{name(index)};
        if (depth) all.push_back(depthName(index));
        if (ids) all.insert(all.end(), {idsName(index), legendPath(idsName(index)).string()});
        return all;
    }
    InstrumentOutputs instruments(std::size_t index, const RenderOptions& options) const {
        return checkedInstrumentOutputs(depthName(index), idsName(index), options);
    }
};

void addInstrumentPatterns(const CaptureOptions& options, Outputs& outputs) {
    const InstrumentFiles& files = options.instruments;
    // Raw frames are one stream; the images and the legend would need streams of their own.
    if (options.output == "-" && files.requested())
        throw UsageError({files.depth.empty() ? Field::OutputIds : Field::OutputDepth,
                          ": not with -o - (write the frames to files, or capture the images one by one)"});
    if (!files.depth.empty()) outputs.depth.emplace(files.depth.string(), Field::OutputDepth);
    if (!files.ids.empty()) outputs.ids.emplace(files.ids.string(), Field::OutputIds);
}

Outputs checkedOutputs(const CaptureOptions& options, batch::IndexRange frames) {
    Outputs outputs;
    addInstrumentPatterns(options, outputs);
    if (options.output == "-") {
        outputs.raw.emplace(checkedOutput("-", options.render));
        return outputs;
    }
    outputs.pattern.emplace(options.output.string());
    // The first and last frames' folders and names are checked now; a pattern with the
    // number in a folder name has its other folders checked frame by frame.
    if (frames.first < frames.end) {
        for (const std::size_t index : {frames.first, frames.end - 1})
            refuseSharedFiles(checkedOutput(outputs.pattern->path(index), options.render),
                              outputs.instruments(index, options.render));
    }
    return outputs;
}

// Every frame's files, once the scene, --params and the shaders are read: none may be
// one of them (a stat a file).
void refuseFramesOverInputs(const Outputs& outputs, batch::IndexRange frames) {
    if (!outputs.pattern) return;
    for (std::size_t index = frames.first; index < frames.end; ++index)
        for (const std::string& file : outputs.names(index)) io::refuseOverwritingInput(file);
}

// --- One frame's pose --------------------------------------------------------------------

// The pose the single `capture` with the frame's --set values and --time would draw: the
// file's, then every override applied anew. The scene stays as loaded.
class FramePoses {
public:
    FramePoses(const scene::Scene& scene, const RenderOptions& options) : scene_(scene), options_(options) {}

    const scene::Pose& apply(const batch::FrameSpec& spec) {
        std::vector<std::string> fresh;
        for (std::string& note : applyOverrides(options_, scene_, spec.time, spec.values, pose_))
            if (notesSeen_.insert(note).second) fresh.push_back(std::move(note));
        printNotes(fresh);  // each clamped value once per batch, not once per frame
        return pose_;
    }

    // The frame's parameters in the manifest's form.
    std::string parametersJson() const { return capture::parametersJson(scene::posedParameters(scene_, pose_)); }

private:
    const scene::Scene& scene_;
    const RenderOptions& options_;
    scene::Pose pose_;
    std::set<std::string> notesSeen_;
};

// A frame on the device: what its file and manifest line need once its pixels are back.
struct InFlight {
    std::size_t index = 0;
    std::string file;
    std::string parametersJson;
    float time = 0.0f;
    std::vector<image::PngText> text;
    float near = 0.0f, far = 1.0f;  // the frame's camera, for the depth image
    std::string legend;             // the ID image's, when asked for
};

// --- The batch ---------------------------------------------------------------------------

class Batch {
public:
    Batch(const CaptureOptions& options, const scene::Scene& scene, const scenefile::NodePaths& paths,
          const batch::FramePlan& plan, batch::IndexRange frames, Outputs& outputs)
        : options_(options),
          scene_(scene),
          paths_(paths),
          poses_(scene, options.render),
          plan_(plan),
          frames_(frames),
          outputs_(outputs),
          manifest_(options.batch.manifest, options.render, options.batch.skipExisting),
          shading_(shadingFromOptions(options.render)),
          origin_(startCaptureProvenance(options).get()),
          progress_(BatchProgress::styleOption(options.batch.progress, ::isatty(STDERR_FILENO)),
                    frames.end - frames.first) {
        if (options.batch.skipExisting) findFramesDone();
    }

    // Renders the shard on `device`; returns whether it was interrupted.
    bool run(const gpu::Device& device, const render::RendererConfig& config) {
        render::Renderer renderer(device, config);
        renderer.setScene(scene_);
        render::CaptureRing ring(device, renderer, kFramesInFlight);
        instruments_ = config.instruments;
        FrameEncoders encoders(config.extent.width, config.extent.height, encoderThreads());
        InterruptGuard guard;
        progress_.begin();
        try {
            for (std::size_t index = frames_.first; index < frames_.end && !guard.interrupted(); ++index) {
                if (skipped(index)) continue;
                submit(device, renderer, ring, encoders, index);
                record(encoders.takeDone());
            }
            while (!ring.empty()) deliver(ring, encoders);
            record(encoders.finish());
        } catch (...) {
            vkDeviceWaitIdle(device.get());  // nothing in flight when the ring goes
            throw;
        }
        progress_.summary(guard.interrupted());
        return guard.interrupted();
    }

    double framesPerSecond() const { return progress_.framesPerSecond(); }

private:
    static unsigned encoderThreads() { return std::clamp(std::thread::hardware_concurrency(), 1u, 4u); }

    uint32_t width() const { return options_.render.width; }
    uint32_t height() const { return options_.render.height; }

    // --skip-existing, before anything is rendered: a frame is done when its file is a
    // complete PNG of this size and, where the manifest lists it, has the sha256 listed
    // (not another frame's copy). The other frames' paths are checked now, so a folder
    // at one is exit 2 before the first render; the manifest loses the lines of frames
    // to be rendered again, so it always describes the files on disk.
    void findFramesDone() {
        done_.assign(frames_.end - frames_.first, false);
        std::map<std::size_t, std::string> onDisk;  // the file's sha256, of done frames listed more than once
        const io::OwnOutputReads ownFiles;  // the frames read back are no inputs
        for (std::size_t index = frames_.first; index < frames_.end; ++index) {
            const std::string file = outputs_.name(index);
            const std::vector<std::string> listed = manifest_.listedSha256(index);
            bool done = image::isCompletePng(file, width(), height()) && instrumentsComplete(index);
            if (done && !listed.empty()) {
                const std::string sha = io::sha256HexOfFile(file);  // streamed
                done = std::find(listed.begin(), listed.end(), sha) != listed.end();
                if (done && listed.size() > 1) onDisk[index] = sha;
            }
            if (!done) {
                checkedOutput(file, options_.render);
                outputs_.instruments(index, options_.render);
            }
            done_[index - frames_.first] = done;
        }
        std::set<std::size_t> kept;  // each frame's first good line only
        manifest_.dropLines([&](const batch::ListedLine& line) {
            if (line.index < frames_.first || line.index >= frames_.end) return false;  // not this shard's
            if (!done_[line.index - frames_.first]) return true;
            const auto disk = onDisk.find(line.index);
            if (disk != onDisk.end() && disk->second != line.sha256) return true;
            return !kept.insert(line.index).second;
        });
    }

    // --skip-existing: the frame's depth and ID images are complete 16-bit PNGs of this
    // size, and its legend a file (each is written whole, by rename).
    bool instrumentsComplete(std::size_t index) const {
        const auto complete = [&](const std::string& file) {
            return image::isCompletePng(file, width(), height(), image::PngLayout::Grey16);
        };
        if (outputs_.depth && !complete(outputs_.depthName(index))) return false;
        if (!outputs_.ids) return true;
        std::error_code error;
        return complete(outputs_.idsName(index)) &&
               std::filesystem::is_regular_file(legendPath(outputs_.idsName(index)), error);
    }

    // The manifest's view of a done frame's depth and ID images and legend, read back.
    std::vector<batch::ExtraFile> extraFilesOnDisk(std::size_t index) const {
        std::vector<batch::ExtraFile> extras;
        const auto add = [&](const char* key, const std::string& file) {
            extras.push_back({key, file, io::sha256HexOfFile(file)});
        };
        if (outputs_.depth) add("depth", outputs_.depthName(index));
        if (outputs_.ids) {
            add("ids", outputs_.idsName(index));
            add("legend", legendPath(outputs_.idsName(index)).string());
        }
        return extras;
    }

    // --skip-existing: a done frame is not redone; listed in the manifest if an earlier
    // run was killed before listing it.
    bool skipped(std::size_t index) {
        if (!options_.batch.skipExisting || !done_[index - frames_.first]) return false;
        const io::OwnOutputReads ownFiles;  // the frame read back is no input
        const std::string file = outputs_.name(index);
        if (manifest_.wanted(index)) {
            const batch::FrameSpec spec = plan_.frame(index);
            poses_.apply(spec);
            manifest_.append({index, file, poses_.parametersJson(), spec.time, io::sha256HexOfFile(file),
                              extraFilesOnDisk(index)});
        }
        progress_.finished(index, file, true);
        return true;
    }

    void submit(const gpu::Device& device, render::Renderer& renderer, render::CaptureRing& ring,
                FrameEncoders& encoders, std::size_t index) {
        const batch::FrameSpec spec = plan_.frame(index);
        const scene::Pose& pose = poses_.apply(spec);
        if (index == frames_.first)
            for (const std::string& w : scenefile::singularTransformWarnings(scene_, paths_, pose.parameters))
                std::fprintf(stderr, "vkphong: warning: %s\n", w.c_str());
        render::PreparedFrame frame = render::prepareFrame(scene_, pose, float(width()) / float(height()), shading_);
        frame.uniforms.frame = static_cast<uint32_t>(index);  // frame.frame: the frame's number, as in its name

        InFlight info{index, outputs_.name(index), poses_.parametersJson(), spec.time, {}, pose.camera.near,
                      pose.camera.far, {}};
        if (instruments_) checkIdCapacity(frame.draws.size());
        // The tree is the same in every frame, so are its draws' names: the legend is made once.
        if (outputs_.ids && !legend_) legend_ = idLegendJson(scene_, scene::nodePaths(scene_.root), frame.draws);
        if (legend_) info.legend = *legend_;
        if (!options_.noMetadata && !outputs_.raw) {
            CaptureProvenance origin = origin_;
            origin.time = spec.time;
            info.text = captureMetadata(origin, scene::posedParameters(scene_, pose), shading_, renderer.encoding(),
                                        device.physical());
        }
        if (ring.full()) deliver(ring, encoders);
        ring.submit(renderer, frame.draws, frame.uniforms);
        inFlight_.push_back(std::move(info));
    }

    // The oldest frame's pixels: to stdout in order, or to the encoders.
    void deliver(render::CaptureRing& ring, FrameEncoders& encoders) {
        const std::span<const uint8_t> pixels = ring.collect();
        InFlight info = std::move(inFlight_.front());
        inFlight_.pop_front();
        if (outputs_.raw) {
            outputs_.raw->write(pixels);
            const std::string_view bytes(reinterpret_cast<const char*>(pixels.data()), pixels.size());
            const std::string sha = manifest_.wanted(info.index) ? io::sha256Hex(bytes) : std::string();
            record({{info.index, info.file, info.parametersJson, info.time, sha}});
            return;
        }
        // Checked here, before the encoders take it, so a bad folder fails in order.
        io::OutputFile output = checkedOutput(info.file, options_.render);
        std::optional<InstrumentJob> instruments;
        if (instruments_) {
            const std::span<const glm::uvec2> ids = ring.collectedInstruments();
            instruments.emplace(InstrumentJob{outputs_.instruments(info.index, options_.render),
                                              {width(), height(), {ids.begin(), ids.end()}, info.near, info.far,
                                               std::move(info.legend), info.text}});
        }
        encoders.push({info.index, std::move(output), std::vector<uint8_t>(pixels.begin(), pixels.end()),
                       std::move(info.text), std::move(info.parametersJson), info.time, std::move(instruments)});
    }

    void record(const std::vector<FrameDone>& done) {
        for (const FrameDone& frame : done) {
            manifest_.append({frame.index, frame.file, frame.parametersJson, frame.time, frame.sha256, frame.extras});
            progress_.finished(frame.index, frame.file, false);
        }
    }

    const CaptureOptions& options_;
    const scene::Scene& scene_;  // as loaded: each frame draws it at its own pose
    const scenefile::NodePaths& paths_;  // for the warnings' JSON paths
    FramePoses poses_;
    const batch::FramePlan& plan_;
    const batch::IndexRange frames_;
    Outputs& outputs_;
    ManifestFile manifest_;
    const render::ShadingOptions shading_;
    const CaptureProvenance origin_;
    BatchProgress progress_;
    std::vector<bool> done_;  // --skip-existing: by index - frames_.first
    std::deque<InFlight> inFlight_;
    std::optional<std::string> legend_;  // --output-ids: every frame's legend, made with the first
    bool instruments_ = false;  // --output-depth, --output-ids: the ring reads them back too
};

// Parse errors of the batch library are bad usage, like CLI11's.
template <typename F>
auto asUsage(F&& body) {
    try {
        return body();
    } catch (const batch::BatchError& e) {
        throw UsageError(e.what());
    }
}

}  // namespace

int runBatchCapture(const CaptureOptions& options) {
    PhaseTimer timer(options.timings);
    const RenderOptions& ro = options.render;
    const bool validating = ro.validate || gpu::validationRequestedByEnvironment();
    // Made while the scene loads (capture_gpu.h), unless the layer is on.
    CaptureGpu gpu({validating, {}, {}}, {ro.device, {}}, !validating);
    checkInstrumentRequest(options.instruments, ro);
    if (!options.batch.manifest.empty()) checkReadableOutput(options.batch.manifest, Field::Manifest);
    scenefile::NodePaths paths;
    scene::Scene scene = loadSceneFile(ro, &paths);
    for (const std::string& warning : scene.loadWarnings) std::fprintf(stderr, "vkphong: warning: %s\n", warning.c_str());
    timer.mark("load");
    const batch::FramePlan plan = asUsage([&] { return batch::FramePlan(batchRequest(options), parameterNames(scene)); });
    const batch::IndexRange frames = asUsage([&] { return shardFrames(options.batch, plan.count()); });
    Outputs outputs = asUsage([&] { return checkedOutputs(options, frames); });
    render::RendererConfig config = captureRendererConfig(ro, scene);
    config.framesInFlight = kFramesInFlight;
    config.instruments = options.instruments.requested();
    Batch job = asUsage([&] { return Batch(options, scene, paths, plan, frames, outputs); });
    refuseFramesOverInputs(outputs, frames);
    timer.mark("setup");  // the frame plan, the outputs' checks, the renderer's configuration

    gpu.wait(timer);
    const bool interrupted = job.run(gpu.device(), config);
    timer.mark("frames");
    gpu.releaseDevice();  // before the verdict: the layer reports any leak
    timer.mark("teardown");
    if (options.timings) std::fprintf(stderr, "vkphong-timing frames-per-second %.3f\n", job.framesPerSecond());
    if (validationFailed(gpu.instance())) return kExitFailure;
    return interrupted ? kExitInterrupted : kExitOk;
}

}  // namespace vkphong::capture
