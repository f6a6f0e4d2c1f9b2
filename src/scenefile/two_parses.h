// The scene loader's two parses of a scene file (internal to the scene library; the
// tests compare them): parseScene tries the fast one, simdjson's, and falls back on the
// checked one, nlohmann's, which writes every message.
#pragma once

#include "scenefile/node_paths.h"

#include "scene/limits.h"
#include "scene/scene.h"

#include <filesystem>
#include <optional>
#include <string_view>

namespace vkphong::scenefile {

// The scene, or nothing when the fast parse or the reading of its document refused
// anything, or anything failed (`paths` is then untouched). `padded`: kFastPadding
// bytes after `json` may be read (fast_document.h).
std::optional<scene::Scene> parseSceneFast(std::string_view json, const std::filesystem::path& origin,
                                           const scene::Limits& limits, NodePaths* paths, bool padded = false);

// The scene, or import::SceneError with the message ("FILE: PATH: what is wrong").
scene::Scene parseSceneChecked(std::string_view json, const std::filesystem::path& origin, const scene::Limits& limits,
                               NodePaths* paths);

}  // namespace vkphong::scenefile
