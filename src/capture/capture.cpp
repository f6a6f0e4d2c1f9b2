#include "capture/capture.h"

#include "batch/batch_runner.h"
#include "capture_gpu.h"
#include "capture_setup.h"
#include "pixel_printf.h"
#include "capture/errors.h"
#include "capture/metadata.h"
#include "capture/output_check.h"
#include "capture/scene_input.h"
#include "timings.h"

#include "gpu/device.h"
#include "gpu/instance.h"
#include "gpu/pipeline_cache_file.h"
#include "render/capture.h"
#include "render/frame.h"
#include "image/png_file.h"
#include "render/renderer.h"
#include "scene/draw_names.h"
#include "scene/pose.h"

#include <future>
#include <optional>
#include <vector>


namespace vkphong::capture {
namespace {

// What rendering gives back: the PNG, the pixels for --ref, the instruments when asked.
struct Rendered {
    std::vector<uint8_t> png, rgba;
    InstrumentFrame instruments;
};

// What the device is given, all made and checked before it is used.
struct Job {
    scene::Scene& scene;  // its meshes are released once uploaded
    const scene::Pose& pose;
    const render::PreparedFrame& frame;
    const render::RendererConfig& config;
    const render::ShadingOptions& shading;
    const CaptureProvenance& origin;
};

// --output-depth / --output-ids: what their files are made from, read back.
InstrumentFrame instrumentFrame(const Job& job, std::span<const glm::uvec2> pixels,
                                const std::vector<image::PngText>& metadata) {
    return {job.config.extent.width,
            job.config.extent.height,
            {pixels.begin(), pixels.end()},
            job.pose.camera.near,
            job.pose.camera.far,
            idLegendJson(job.scene, scene::nodePaths(job.scene.root), job.frame.draws),
            metadata};
}

// Pipeline, one frame, readback and PNG on `device`.
Rendered renderFrame(const CaptureOptions& options, const Job& job, const gpu::Device& device, PhaseTimer& timer) {
    render::Renderer renderer(device, job.config);
    renderer.setScene(job.scene);
    // The device holds its own copy now, in host memory on lavapipe: the CPU one would
    // keep the largest thing in memory twice through the render.
    std::vector<scene::Mesh>().swap(job.scene.meshes);
    render::Capture capture(device);
    timer.mark("pipeline");

    capture.render(renderer, job.frame.draws, job.frame.uniforms);
    timer.markSplit("record", capture.lastRender().record, "gpu");
    renderer.savePipelineCache();  // the frame's pipelines are built now
    timer.mark("cache");
    const std::span<const uint8_t> pixels = capture.readback(renderer);
    timer.mark("readback");
    const std::vector<image::PngText> metadata =
        options.noMetadata ? std::vector<image::PngText>{}
                           : captureMetadata(job.origin, scene::posedParameters(job.scene, job.pose), job.shading,
                                             job.config.encoding, device.physical());
    Rendered rendered;
    rendered.png = image::encodePng(job.config.extent.width, job.config.extent.height, pixels, metadata);
    if (!options.reference.ref.empty()) rendered.rgba.assign(pixels.begin(), pixels.end());
    if (job.config.instruments) rendered.instruments = instrumentFrame(job, capture.readbackInstruments(renderer), metadata);
    timer.mark("png");
    return rendered;
}

}  // namespace

int runCapture(const CaptureOptions& options) {
    if (options.batch.requested()) return runBatchCapture(options);
    PhaseTimer timer(options.timings);
    const RenderOptions& ro = options.render;
    const bool validating = ro.validate || gpu::validationRequestedByEnvironment();
    // Made while the scene loads, unless the layer is on: its messages come after the
    // scene's checks, and --pixel's pass makes and ends its instance first.
    CaptureGpu gpu({validating, {}, {}}, {ro.device, {}}, !validating && options.pixel.empty());
    // Everything about the input and the output is checked before any Vulkan object is
    // used or any error of making them is reported (capture_gpu.h).
    checkInstrumentRequest(options.instruments, ro);
    const io::OutputFile output = checkedOutput(options.output, ro);
    const InstrumentOutputs instrumentOutputs =
        checkedInstrumentOutputs(options.instruments.depth, options.instruments.ids, ro);
    refuseSharedFiles(output, instrumentOutputs);
    std::optional<ReferenceCheck> reference;
    if (!options.reference.ref.empty()) reference.emplace(options.reference, ro, output);
    const std::optional<render::Pixel> pixel = pixelOption(options.pixel, ro);
    const render::ShadingOptions shading = shadingFromOptions(ro);
    std::future<CaptureProvenance> hashing = startCaptureProvenance(options);
    scene::PosedScene posed = loadSceneWithOverrides(ro);
    timer.mark("load");
    const render::PreparedFrame frame =
        render::prepareFrame(posed.scene, posed.pose, float(ro.width) / float(ro.height), shading);
    timer.mark("traversal");
    render::RendererConfig config = captureRendererConfig(ro, posed.scene);
    config.instruments = options.instruments.requested();
    config.pipelineCacheFolder = gpu::pipelineCacheFolder(gpu::cacheEnvironment());
    if (config.instruments) checkIdCapacity(frame.draws.size());
    const bool printing = pixel && pixelPrintfWanted(config, ro);
    // Every input is read now (imports, buffers, images, shader includes): none may be
    // an output, the heat map's included.
    output.refuseInputs();
    for (const auto* file : {&instrumentOutputs.depth, &instrumentOutputs.ids, &instrumentOutputs.legend})
        if (*file) (*file)->refuseInputs();
    if (reference) reference->refuseInputs();
    const CaptureProvenance origin = hashing.get();
    timer.mark("setup");  // the renderer's configuration, the last checks, the wait for the hash

    // Before the normal pass, which releases the scene's meshes once uploaded.
    const int printfMessages = printing ? printPixel(ro, posed.scene, frame, config, *pixel) : 0;
    if (printing) timer.mark("printf");
    if (validating && validationFailed(printfMessages)) return kExitFailure;
    gpu.wait(timer);
    const Rendered rendered =
        renderFrame(options, {posed.scene, posed.pose, frame, config, shading, origin}, gpu.device(), timer);
    // Every device object is gone before the verdict, so the layer has reported any leak.
    gpu.releaseDevice();
    timer.mark("teardown");
    if (validationFailed(gpu.instance())) return kExitFailure;

    // The instruments first: the colour image, the one always asked for, is written last.
    writeInstruments(instrumentOutputs, rendered.instruments);
    output.write(rendered.png);
    timer.mark("write");
    return reference ? reference->finish(rendered.rgba) : kExitOk;
}

}  // namespace vkphong::capture
