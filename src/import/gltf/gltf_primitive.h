// One glTF mesh primitive as a vkphong Mesh (internal to the scene library): the
// triangle modes made into a triangle list, the line modes into a line list, points as
// points, indices checked against the vertices, and the file's normals used, or flat
// ones computed for triangles where it has none.
#pragma once

#include "gltf/gltf_accessor.h"
#include "scene/mesh.h"

#include <tiny_gltf.h>

#include <cstddef>
#include <string>

namespace vkphong::import {

// TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN (the others are POINTS and the LINE modes).
bool isTriangleMode(int mode);

// How many triangles the primitive makes, from its accessors' counts, before any is read;
// a point or line counts as one (the limits bound memory, and each costs no more).
std::size_t triangleCount(const AccessorReader& reader, const tinygltf::Primitive& p);

struct PrimitiveMesh {
    scene::Mesh mesh;
    std::size_t repairedNormals = 0;  // zero or non-finite normals replaced (see primitiveMesh)
    std::size_t droppedTriangles = 0;  // with an index past the vertices (TRIANGLES only)
};

// The primitive at `where` ("meshes[0].primitives[1]"), of any mode (0-6). POINTS keeps
// its corners; LINES pairs them (a lone last one dropped); LINE_STRIP joins each to the
// next and LINE_LOOP the last back to the first, as a line list; their vertices keep the
// file's normals, or 0 without. Triangles that repeat a vertex (a strip's restarts) are
// dropped. With NORMAL, each triangle
// vertex keeps its normal, normalised; one of zero length or not finite is replaced by
// the normalised sum of its triangles' normals (counted in repairedNormals). Without,
// each triangle gets three vertices of its own with its flat normal, and triangles
// without area are dropped. A TRIANGLES primitive's triangles with an index past the
// vertices are dropped (counted in droppedTriangles) while some are left. Throws std::runtime_error "FILE: where...: what".
PrimitiveMesh primitiveMesh(const AccessorReader& reader, const tinygltf::Primitive& p, const std::string& where);

}  // namespace vkphong::import
