#include "capture_setup.h"

#include "glsl/glsl_compiler.h"
#include "io/input_file.h"
#include "io/sha256.h"
#include "render/shader_files.h"

namespace vkphong::capture {

render::ShaderCode captureShaders(const RenderOptions& options) {
    const render::ShaderPaths paths = render::shaderPaths(options.vert, options.frag);
    if (!paths.custom) return render::builtinShaders();
    // A custom stage is checked against its partner, so the built-in one is compiled
    // from source too.
    render::ShaderFiles files(paths);
    render::ShaderFiles::Compiled compiled = files.compile();
    if (!compiled.errors.empty()) throw glsl::ShaderError(compiled.errors);
    return std::move(compiled.code);
}

std::future<CaptureProvenance> startCaptureProvenance(const CaptureOptions& options) {
    if (options.noMetadata) return std::async(std::launch::deferred, [] { return CaptureProvenance{}; });
    io::checkInputFile(options.render.scene);
    return std::async(std::launch::async, [&options] {
        return CaptureProvenance{io::sha256HexOfFile(options.render.scene), options.commandLine, options.render.time};
    });
}

}  // namespace vkphong::capture
