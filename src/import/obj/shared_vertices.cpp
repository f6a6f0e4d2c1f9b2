#include "obj/shared_vertices.h"

#include "io/huge_pages.h"

#include <algorithm>
#include <array>
#include <cstring>

namespace vkphong::import {
namespace {

constexpr std::size_t kVertexWords = 18;
static_assert(sizeof(scene::Vertex) == kVertexWords * sizeof(float), "Vertex is floats without padding: its bytes are its key");

// FNV-1a over the vertex's words, then the splitmix64 finaliser; the table uses the
// high 32 bits, which that mixes from every word.
std::uint32_t hashOf(const scene::Vertex& v) {
    std::array<std::uint32_t, kVertexWords> words;
    std::memcpy(words.data(), &v, sizeof v);
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (const std::uint32_t w : words) h = (h ^ w) * 0x100000001b3ull;
    h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
    h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
    return static_cast<std::uint32_t>((h ^ (h >> 31)) >> 32);
}

}  // namespace

std::uint32_t SharedVertices::add(const scene::Vertex& v) {
    if (2 * (mesh_.vertices.size() + 1) > slots_.size()) grow();
    const std::uint64_t hash = hashOf(v);
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = hash & mask;; i = (i + 1) & mask) {
        const std::uint64_t slot = slots_[i];
        if (slot == 0) {
            mesh_.vertices.push_back(v);
            slots_[i] = hash << 32 | mesh_.vertices.size();
            const auto index = static_cast<std::uint32_t>(mesh_.vertices.size() - 1);
            mesh_.indices.push_back(index);
            return index;
        }
        const auto index = static_cast<std::uint32_t>(slot) - 1;
        if (slot >> 32 == hash && std::memcmp(&mesh_.vertices[index], &v, sizeof v) == 0) {
            mesh_.indices.push_back(index);
            return index;
        }
    }
}

void SharedVertices::reserve(std::size_t vertices, std::size_t corners) {
    if (!slots_.empty()) return;
    vertices = std::min(vertices, corners);  // never more vertices than corners
    std::size_t slots = 64;
    while (slots < 2 * vertices) slots *= 2;
    slots_.reserve(slots);
    io::adviseHugePages(slots_);
    slots_.assign(slots, 0);
    mesh_.vertices.reserve(vertices);
    mesh_.indices.reserve(corners);
    io::adviseHugePages(mesh_.vertices);
    io::adviseHugePages(mesh_.indices);
}

void SharedVertices::grow() {
    std::vector<std::uint64_t> old = std::move(slots_);
    slots_.assign(old.empty() ? 64 : 2 * old.size(), 0);
    for (const std::uint64_t slot : old) {
        if (slot != 0) place(slot);
    }
}

void SharedVertices::place(std::uint64_t slot) {
    const std::size_t mask = slots_.size() - 1;
    std::size_t i = (slot >> 32) & mask;
    while (slots_[i] != 0) i = (i + 1) & mask;
    slots_[i] = slot;
}

}  // namespace vkphong::import
