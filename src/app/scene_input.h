// Loading the scene a command names, with its --set overrides applied.
#pragma once

#include "render_options.h"

#include "scene/scene.h"

namespace vkphong::app {

// The scene file with the --set overrides applied. On stderr, once per call: a
// "vkphong: note: --set NAME=VALUE: clamped to max M" per clamped override and a
// "vkphong: warning: ..." per singular transform (scene::singularTransformWarnings).
scene::Scene loadSceneWithOverrides(const RenderOptions& options);

}  // namespace vkphong::app
