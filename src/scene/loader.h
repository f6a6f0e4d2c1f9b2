// Reads a scene file, strictly: every error names the file, the JSON path of the bad
// element and what is wrong, e.g.
//   robot.json: root.children[1].transform[0].rotate.axis: axis must not be zero
#pragma once

#include "scene.h"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace vkphong::scene {

class SceneError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Nodes nested deeper than this are refused: the loader and traversal recurse per level
// and would exhaust the call stack.
inline constexpr int kMaxNodeDepth = 1000;

// How much one scene may hold, so that a broken or hostile file is refused with a
// message instead of exhausting memory or time (docs/scene_format.md, "Limits"). The
// input files themselves are limited in size by io::inputSizeLimit().
struct Limits {
    std::size_t nodes = 100'000;
    std::size_t geometry = 100'000;               // geometry items in all nodes: draws per frame
    std::size_t meshTriangles = kMaxObjTriangles;  // in one OBJ file
    std::size_t sceneTriangles = 8'000'000;       // in all distinct meshes, each counted once
};

// Loads and validates; obj meshes resolve relative to the file's folder. The scene's
// inputFiles are the file itself, then each OBJ it read.
Scene loadScene(const std::filesystem::path& file, const Limits& limits = {});

// The same from text; `origin` names the file in messages and anchors obj paths. The
// scene's inputFiles are the OBJs it read (the text came from no file).
Scene parseScene(std::string_view json, const std::filesystem::path& origin, const Limits& limits = {});

// `--set name=value`: sets the parameter, clamped to its min/max. An unknown name or a
// value that is not finite throws SceneError naming it. Returns a note when the value
// was clamped: "clamped to max 180".
std::optional<std::string> setParameter(Scene& scene, std::string_view name, float value);

// Parses "name=value" as given on the command line; throws SceneError if malformed:
// "--set \"theta\": expected NAME=VALUE", "--set theta=abc: the value must be a finite number".
std::pair<std::string, float> parseAssignment(std::string_view text);

}  // namespace vkphong::scene
