#include "scene_input.h"

#include "errors.h"

#include "gpu/glsl_compiler.h"
#include "render/shader_files.h"
#include "scene/loader.h"

namespace vkphong::app {

scene::Scene loadSceneWithOverrides(const RenderOptions& options) {
    scene::Scene scene = scene::loadScene(options.scene);
    for (const std::string& text : options.assignments) {
        const auto [name, value] = scene::parseAssignment(text);
        scene::setParameter(scene, name, value);
    }
    return scene;
}

render::ShadingMode shadingModeOption(const std::string& name) {
    if (auto mode = render::parseShadingMode(name)) return *mode;
    throw UsageError("--shading " + name + ": unknown mode (modes: " + render::shadingModeList() + ")");
}

render::Interpolation interpolationOption(const std::string& name) {
    if (auto interpolation = render::parseInterpolation(name)) return *interpolation;
    throw UsageError("--interpolation " + name + ": unknown mode (modes: " + render::interpolationList() + ")");
}

render::Term termOption(const std::string& name) {
    if (auto term = render::parseTerm(name)) return *term;
    throw UsageError("--term " + name + ": unknown term (terms: " + render::termList() + ")");
}

render::ShadingOptions shadingFromOptions(const RenderOptions& options) {
    return {shadingModeOption(options.shading), interpolationOption(options.interpolation), termOption(options.term)};
}

render::ShaderCode shaderOptions(const RenderOptions& options) {
    if (options.vert.empty() && options.frag.empty()) return render::builtinShaders();
    // A custom stage is checked against its partner, so the built-in one is compiled
    // from source too.
    render::ShaderFiles files(options.vert.empty() ? gpu::builtinShaderDir() / "phong.vert" : options.vert,
                              options.frag.empty() ? gpu::builtinShaderDir() / "phong.frag" : options.frag);
    render::ShaderFiles::Compiled compiled = files.compile();
    if (!compiled.errors.empty()) throw gpu::ShaderError(compiled.errors);
    return std::move(compiled.code);
}

}  // namespace vkphong::app
