// Reads a scene file, strictly: every error names the file, the JSON path of the bad
// element and what is wrong, e.g.
//   robot.json: root.children[1].transform[0].rotate.axis: axis must not be zero
#pragma once

#include "scenefile/node_paths.h"

#include "scene/limits.h"
#include "scene/pose.h"
#include "scene/scene.h"
#include "import/scene_error.h"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace vkphong::scenefile {

// Loads and validates; obj meshes resolve relative to the file's folder. The scene's
// inputFiles are the file itself, then each OBJ it read. `paths`, when given, receives
// where the file holds each node, for messages (singularTransformWarnings).
scene::Scene loadScene(const std::filesystem::path& file, const scene::Limits& limits = {}, NodePaths* paths = nullptr);

// The same from text; `origin` names the file in messages and anchors obj paths. The
// scene's inputFiles are the OBJs it read (the text came from no file).
scene::Scene parseScene(std::string_view json, const std::filesystem::path& origin, const scene::Limits& limits = {},
                 NodePaths* paths = nullptr);

// A parameter assignment refused, "SUBJECT: PROBLEM" with the name or the assignment as
// subject; the caller says where the assignment came from (the command line prefixes
// "--set ").
class AssignmentError : public import::SceneError {
public:
    AssignmentError(const std::string& subject, const std::string& problem) : import::SceneError(subject + ": " + problem) {}
};

// `--set name=value`: sets the pose's value of the scene's parameter `name`, clamped to
// its min/max. An unknown name or a value that is not finite throws AssignmentError
// naming it. Returns a note when the value was clamped: "clamped to max 180".
std::optional<std::string> setParameter(const scene::Scene& scene, scene::Pose& pose, std::string_view name,
                                        float value);
// The same on the file's values (Parameter::value): the scene as if the file said so.
std::optional<std::string> setParameter(scene::Scene& scene, std::string_view name, float value);

// Parses "name=value" as given on the command line; throws AssignmentError if malformed:
// "\"theta\": expected NAME=VALUE", "theta=abc: the value must be a finite number".
std::pair<std::string, float> parseAssignment(std::string_view text);

}  // namespace vkphong::scenefile
