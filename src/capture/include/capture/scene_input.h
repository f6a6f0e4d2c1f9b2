// Loading the scene a command names, and the pose its overrides give it: the Scene stays
// as loaded, the overrides (--time, --set, a frame's values, the camera options) go into
// a scene::Pose.
#pragma once

#include "capture/render_options.h"

#include "scene/pose.h"
#include "scene/scene.h"
#include "scenefile/node_paths.h"

#include <span>
#include <string>
#include <utility>
#include <vector>

namespace vkphong::capture {

// The scene file and its pose with the overrides. On stderr, once per call: a
// "vkphong: note: --set NAME=VALUE: clamped to max M" per clamped override and a
// "vkphong: warning: ..." per singular transform (scenefile::singularTransformWarnings).
scene::PosedScene loadSceneWithOverrides(const RenderOptions& options);

// Its two steps, for a batch that poses the scene anew per frame:
// the file (or the model file's own scene) with no override (and, when `paths` is
// given, where the file holds each node, for singularTransformWarnings),
scene::Scene loadSceneFile(const RenderOptions& options, scenefile::NodePaths* paths = nullptr);
// then the pose: the file's, with the animation at `time`, --set, `values` (a frame's own,
// after --set) and the camera options. Returns the notes for clamped values, to print
// with printNotes.
std::vector<std::string> applyOverrides(const RenderOptions& options, const scene::Scene& scene, float time,
                                        std::span<const std::pair<std::string, float>> values, scene::Pose& pose);
void printNotes(const std::vector<std::string>& notes);

}  // namespace vkphong::capture
