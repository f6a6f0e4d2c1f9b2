#include "capture.h"

#include "errors.h"
#include "output_check.h"
#include "scene_input.h"
#include "timings.h"

#include "gpu/device.h"
#include "gpu/glsl_compiler.h"
#include "gpu/instance.h"
#include "render/capture.h"
#include "render/frame.h"
#include "render/png_file.h"
#include "render/renderer.h"
#include "render/shader_files.h"
#include "scene/traverse.h"


namespace vkphong::app {
namespace {

// The built-in shaders, with --vert/--frag compiled in their place where given.
render::ShaderCode shaderOptions(const RenderOptions& options) {
    const render::ShaderPaths paths = render::shaderPaths(options.vert, options.frag);
    if (!paths.custom) return render::builtinShaders();
    // A custom stage is checked against its partner, so the built-in one is compiled
    // from source too.
    render::ShaderFiles files(paths);
    render::ShaderFiles::Compiled compiled = files.compile();
    if (!compiled.errors.empty()) throw gpu::ShaderError(compiled.errors);
    return std::move(compiled.code);
}

}  // namespace

int runCapture(const CaptureOptions& options) {
    PhaseTimer timer(options.timings);
    const RenderOptions& ro = options.render;
    // Everything about the input and the output is checked before any Vulkan object exists.
    const io::OutputFile output = checkedOutput(options.output, ro);
    const render::ShadingOptions shading = shadingFromOptions(ro);
    const scene::Scene scene = loadSceneWithOverrides(ro);
    scene::MatrixStack stack;
    const scene::DrawList draws = scene::traverse(scene, scene.parameterValues(), stack);
    const float aspect = float(ro.width) / float(ro.height);
    const shader::FrameUniforms frame = render::makeFrameUniforms(scene, aspect, shading);
    render::RendererConfig config;
    config.extent = {ro.width, ro.height};
    config.samples = ro.samples;
    config.shaders = shaderOptions(ro);
    timer.mark("scene");

    gpu::Instance instance({ro.validate || gpu::validationRequestedByEnvironment(), {}});
    timer.mark("instance");
    std::vector<uint8_t> png;
    {
        gpu::Device device(instance, {ro.device, {}});
        timer.mark("device");

        render::Renderer renderer(device, config);
        renderer.setScene(scene);
        render::Capture capture(device);
        timer.mark("pipeline");

        capture.render(renderer, draws, frame);
        timer.mark("render");
        const std::span<const uint8_t> pixels = capture.readback(renderer);
        timer.mark("readback");
        png = render::encodePng(ro.width, ro.height, pixels);
        timer.mark("png");
    }  // all device objects are gone: the layer has reported any leak by now
    timer.mark("teardown");
    if (validationFailed(instance)) return kExitFailure;

    output.write(png);
    timer.mark("write");
    return kExitOk;
}

}  // namespace vkphong::app
