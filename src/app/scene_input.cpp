#include "scene_input.h"

#include "errors.h"

#include "gpu/glsl_compiler.h"
#include "render/shader_files.h"
#include "scene/loader.h"
#include "scene/transform_check.h"

#include <cstdio>

namespace vkphong::app {
namespace {

void printAll(const char* kind, const std::vector<std::string>& lines) {
    for (const std::string& line : lines) std::fprintf(stderr, "vkphong: %s: %s\n", kind, line.c_str());
}

}  // namespace

// Notes and warnings are printed once the scene has loaded with every override, so a
// run that fails prints its one error alone; the viewer prints them again per reload,
// never per frame.
scene::Scene loadSceneWithOverrides(const RenderOptions& options) {
    scene::Scene scene = scene::loadScene(options.scene);
    std::vector<std::string> notes;
    for (const std::string& text : options.assignments) {
        const auto [name, value] = scene::parseAssignment(text);
        if (auto clamped = scene::setParameter(scene, name, value)) notes.push_back("--set " + text + ": " + *clamped);
    }
    printAll("note", notes);
    printAll("warning", scene::singularTransformWarnings(scene, scene.parameterValues()));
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
    const render::ShaderPaths paths = render::shaderPaths(options.vert, options.frag);
    if (!paths.custom) return render::builtinShaders();
    // A custom stage is checked against its partner, so the built-in one is compiled
    // from source too.
    render::ShaderFiles files(paths);
    render::ShaderFiles::Compiled compiled = files.compile();
    if (!compiled.errors.empty()) throw gpu::ShaderError(compiled.errors);
    return std::move(compiled.code);
}

}  // namespace vkphong::app
