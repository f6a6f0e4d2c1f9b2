#include "scene_input.h"

#include "errors.h"

#include "gpu/glsl_compiler.h"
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
    render::ShaderCode code = render::builtinShaders();
    if (!options.vert.empty()) code.vertex = gpu::compileGlslFileOrThrow(options.vert);
    if (!options.frag.empty()) code.fragment = gpu::compileGlslFileOrThrow(options.frag);
    return code;
}

}  // namespace vkphong::app
