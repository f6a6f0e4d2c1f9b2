// How deep and how large a scene may be: the scene file reader and the importers refuse
// what exceeds these with a message, before they build it; the renderer sizes its light
// array and textures by them.
#pragma once

#include <cstddef>
#include <cstdint>

namespace vkphong::scene {

// Nodes nested deeper than this are refused: the loader and traversal recurse per level
// and would exhaust the call stack.
inline constexpr int kMaxNodeDepth = 1000;

// The most triangles one OBJ may hold by default. Each has at most three vertices of
// its own, so 12 million vertices: far inside what the uint32 indices can address.
inline constexpr std::size_t kMaxObjTriangles = 4'000'000;

// The renderer's per-frame light array has this many slots (shaders/shared.h).
inline constexpr std::size_t kMaxLights = 8;

// The most texels along either side of a texture (Vulkan guarantees 4096; lavapipe
// offers 16384).
inline constexpr std::uint32_t kMaxTextureSide = 16384;

// How much one scene may hold, so that a broken or hostile file is refused with a
// message instead of exhausting memory or time (docs/scene_format.md, "Limits"). The
// input files themselves are limited in size by io::inputSizeLimit().
struct Limits {
    std::size_t nodes = 100'000;
    std::size_t geometry = 100'000;               // geometry items in all nodes: draws per frame
    std::size_t meshTriangles = kMaxObjTriangles;  // in one OBJ file
    std::size_t sceneTriangles = 8'000'000;       // in all distinct meshes, each counted once
};

// What the scene holds already, against Limits, so an imported model's own nodes,
// geometry and triangles are refused with the loader's messages before they are built.
struct ImportBudget {
    Limits limits;
    std::size_t nodes = 0, geometry = 0, triangles = 0;  // used so far
    int depth = 1;  // the depth of the node the model goes under (root is 1)
    std::size_t lights = 0;  // used so far, against kMaxLights
};

}  // namespace vkphong::scene
