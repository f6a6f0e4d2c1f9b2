// Loading the scene a command names, with its --set overrides applied.
#pragma once

#include "capture/render_options.h"

#include "scene/scene.h"
#include "scenefile/node_paths.h"

#include <span>
#include <string>
#include <utility>
#include <vector>

namespace vkphong::capture {

// The scene file with the --set overrides applied. On stderr, once per call: a
// "vkphong: note: --set NAME=VALUE: clamped to max M" per clamped override and a
// "vkphong: warning: ..." per singular transform (scene::singularTransformWarnings).
scene::Scene loadSceneWithOverrides(const RenderOptions& options);

// Its two steps, for a batch that sets the parameters anew per frame:
// the file (or the model file's own scene) with no override (and, when `paths` is
// given, where the file holds each node, for singularTransformWarnings),
scene::Scene loadSceneFile(const RenderOptions& options, scene::NodePaths* paths = nullptr);
// then the animation at `time`, --set, `values` (a frame's own, after --set) and the
// camera options. Returns the notes for clamped values, to print with printNotes.
std::vector<std::string> applyOverrides(const RenderOptions& options, scene::Scene& scene, float time,
                                        std::span<const std::pair<std::string, float>> values);
void printNotes(const std::vector<std::string>& notes);

}  // namespace vkphong::capture
