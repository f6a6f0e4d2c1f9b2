// Tangents for a normal-mapped mesh that brings none (glTF without TANGENT), made from its
// UVs when it is uploaded: per vertex, the sum of its triangles' dP/du made perpendicular
// to the normal, and the sign that makes cross(N, T) w point up the image (-dP/dv: uv's v
// runs down it), glTF's convention. Lengyel's method: MikkTSpace's frame wherever a
// vertex's triangles agree, which is every vertex of a mesh whose UVs are not mirrored or
// split around it. A frame from per-fragment derivatives of position and uv would need
// no pass over the mesh, but it is constant per triangle (faceted on a curved mesh) and
// on lavapipe it drew a line of wrong pixels along every triangle edge (the helper lanes
// of the quads an edge cuts read the map's uv transform from the buffer as zeros).
#pragma once

#include "scene/mesh.h"

#include <cstdint>
#include <vector>

namespace vkphong::render {

// Whether `mesh` is triangles with no vertex tangent (all 0).
bool lacksTangents(const scene::Mesh& mesh);

// The mesh's vertices with tangents from uv set `texCoord` (0: uv, 1: uv1); a vertex
// whose triangles have no uv area keeps tangent 0 (the shader then derives one).
std::vector<scene::Vertex> withTangents(const scene::Mesh& mesh, uint32_t texCoord);

}  // namespace vkphong::render
