// How deep and how large a scene may be: the scene file reader and the importers refuse
// what exceeds these with a message, before they build it.
#pragma once

#include "scene/mesh.h"

#include <cstddef>

namespace vkphong::scene {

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

}  // namespace vkphong::scene
