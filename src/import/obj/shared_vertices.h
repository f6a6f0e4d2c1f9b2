// An indexed mesh built corner by corner, corners equal in every attribute (position,
// normal, texture coordinate, colour) sharing one vertex. An open-addressing hash table
// of vertex indices (8 bytes a slot, no node per vertex), so the millions of corners of a
// large OBJ are indexed in a fraction of a second.
#pragma once

#include "scene/mesh.h"

#include <cstdint>
#include <vector>

namespace vkphong::import {

class SharedVertices {
public:
    // Appends the index of `v`, a new vertex unless an equal one (bit for bit: -0 is not
    // 0, which only costs a vertex) was added before; returns that index.
    std::uint32_t add(const scene::Vertex& v);
    // Sizes the table for about `vertices` vertices and the index list for `corners`,
    // before the first add(): a large mesh then neither rehashes nor copies itself as it
    // grows (each doubling also touches fresh memory, page faults that cost more here).
    void reserve(std::size_t vertices, std::size_t corners);
    // Appends `index` again: a vertex add() returned, known equal without a look-up.
    void repeat(std::uint32_t index) { mesh_.indices.push_back(index); }
    scene::Mesh take() { return std::move(mesh_); }

private:
    void grow();
    void place(std::uint64_t slot);

    scene::Mesh mesh_;
    // Each slot 0 (empty) or the vertex's 32-bit hash above its index + 1; a power of two
    // of them, at most half full.
    std::vector<std::uint64_t> slots_;
};

}  // namespace vkphong::import
