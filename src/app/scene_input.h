// Loading the scene a command names, with its --set overrides applied, and
// reading the options every rendering command shares.
#pragma once

#include "capture.h"

#include "render/renderer.h"
#include "render/shading.h"
#include "scene/scene.h"

namespace vkphong::app {

// The scene file with the --set overrides applied. On stderr, once per call: a
// "vkphong: note: --set NAME=VALUE: clamped to max M" per clamped override and a
// "vkphong: warning: ..." per singular transform (scene::singularTransformWarnings).
scene::Scene loadSceneWithOverrides(const RenderOptions& options);

// --shading MODE; throws UsageError naming the modes for an unknown one.
render::ShadingMode shadingModeOption(const std::string& name);
// --interpolation MODE and --term TERM, likewise.
render::Interpolation interpolationOption(const std::string& name);
render::Term termOption(const std::string& name);
// All three from the options.
render::ShadingOptions shadingFromOptions(const RenderOptions& options);

// The built-in shaders, with --vert/--frag compiled in their place where given.
render::ShaderCode shaderOptions(const RenderOptions& options);

}  // namespace vkphong::app
