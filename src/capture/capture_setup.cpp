#include "capture_setup.h"

#include "glsl/glsl_compiler.h"
#include "io/input_file.h"
#include "io/sha256.h"
#include "render/shader_files.h"

namespace vkphong::capture {

namespace {

render::ShaderCode compiled(const render::ShaderPaths& paths) {
    // A custom stage is checked against its partner, so the built-in one is compiled
    // from source too.
    render::ShaderFiles files(paths);
    render::ShaderFiles::Compiled compiled = files.compile();
    if (!compiled.errors.empty()) throw glsl::ShaderError(compiled.errors);
    return std::move(compiled.code);
}

}  // namespace

render::ShaderCode captureShaders(const RenderOptions& options) {
    if (options.scene.empty()) return render::builtinShaders();  // --frag is the screen shader
    const render::ShaderPaths paths = render::shaderPaths(options.vert, options.frag);
    return paths.custom ? compiled(paths) : render::builtinShaders();
}

render::RendererConfig captureRendererConfig(const RenderOptions& options) {
    render::RendererConfig config;
    config.extent = {options.width, options.height};
    config.samples = options.samples;
    config.shaders = captureShaders(options);
    config.noScene = options.scene.empty();
    const std::filesystem::path& screen = config.noScene ? options.frag : options.post;
    if (!screen.empty()) config.screenShader = compiled(render::screenShaderPaths(screen)).fragment;
    return config;
}

std::future<CaptureProvenance> startCaptureProvenance(const CaptureOptions& options) {
    if (options.noMetadata) return std::async(std::launch::deferred, [] { return CaptureProvenance{}; });
    // With no scene, what the image is made from is the fragment shader.
    const std::filesystem::path& source = options.render.scene.empty() ? options.render.frag : options.render.scene;
    io::checkInputFile(source);
    return std::async(std::launch::async, [&options, source] {
        return CaptureProvenance{io::sha256HexOfFile(source), options.commandLine, options.render.time};
    });
}

}  // namespace vkphong::capture
