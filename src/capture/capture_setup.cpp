#include "capture_setup.h"

#include "render/vertex_fed.h"

#include "capture/errors.h"
#include "capture/playground_inputs.h"

#include "glsl/glsl_compiler.h"
#include "io/input_file.h"
#include "io/sha256.h"
#include "glsl/user_values.h"
#include "render/shader_files.h"

#include <cstdio>

namespace vkphong::capture {

namespace {

render::ShaderFiles::Compiled compiled(const render::ShaderPaths& paths) {
    // A custom stage is checked against its partner, so the built-in one is compiled
    // from source too.
    render::ShaderFiles files(paths);
    render::ShaderFiles::Compiled compiled = files.compile();
    if (!compiled.errors.empty()) throw glsl::ShaderError(compiled.errors);
    return compiled;
}

// The scene's pair: --vert/--frag compiled where given (with what they let the user set).
render::ShaderFiles::Compiled sceneShaders(const RenderOptions& options) {
    const render::ShaderPaths paths = render::shaderPaths(options.vert, options.frag);
    if (options.scene.empty() || !paths.custom) return {render::builtinShaders(), {}, {}};  // none to set
    return compiled(paths);
}

// "--shading phong" given to a fragment shader that never reads the mode (docs/shaders.md,
// "Warnings"): said once, before anything renders.
void warnIgnoredModes(const RenderOptions& options, const glsl::UserInputs& fragment, const std::filesystem::path& file) {
    using Which = render::IgnoredChoice::Which;
    for (const render::IgnoredChoice& c : render::ignoredChoices(shadingFromOptions(options), fragment.readsShading,
                                                                 fragment.readsInterpolation, fragment.readsTerm)) {
        const Field field = c.which == Which::Mode ? Field::Shading
                            : c.which == Which::Interpolation ? Field::Interpolation
                                                              : Field::Term;
        const std::string text = FieldText{field, " " + c.value + ": " + file.string() +
                                                      " never reads it (no code of it uses that specialization "
                                                      "constant or frame.counts)"}
                                     .str();
        std::fprintf(stderr, "vkphong: warning: %s\n", text.c_str());
    }
}

}  // namespace

render::ShaderCode captureShaders(const RenderOptions& options) { return sceneShaders(options).code; }

render::RendererConfig captureRendererConfig(const RenderOptions& options, const scene::Scene& loaded) {
    render::RendererConfig config;
    config.extent = {options.width, options.height};
    config.encoding = colorEncodingOption(options, options.scene.empty() ? nullptr : &loaded);
    config.samples = options.samples;
    render::ShaderFiles::Compiled scene = sceneShaders(options);
    config.shaders = std::move(scene.code);
    config.noScene = options.scene.empty();
    const std::filesystem::path& screen = config.noScene ? options.frag : options.post;
    glsl::UserInputs screenUser;
    if (!screen.empty()) {
        render::ShaderFiles::Compiled pass = compiled(render::screenShaderPaths(screen, !config.noScene));
        config.screenShader = std::move(pass.code.fragment);
        screenUser = pass.user;
        const std::vector<std::string> conflicts = glsl::mergeUserInputs(scene.user, pass.user, screen.string());
        if (!conflicts.empty()) throw glsl::ShaderError(glsl::errorLines(conflicts));
    }
    // The image's fragment shader: the scene's custom one, or with no scene the --frag shader.
    if (config.noScene) warnIgnoredModes(options, screenUser, options.frag);
    else if (!options.frag.empty()) warnIgnoredModes(options, scene.user, options.frag);
    config.user = userSetContents(playgroundInputs(options, scene.user, loaded.parameters));
    config.plainMaterials = !config.noScene && render::plainMaterials(loaded);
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
