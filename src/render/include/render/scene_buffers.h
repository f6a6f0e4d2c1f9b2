// The scene's meshes and materials on the GPU: all meshes in one vertex and one
// index buffer, each mesh a range; materials in a storage buffer the fragment
// shader indexes with the push constant's material index.
#pragma once

#include "shared.h"

#include "gpu/buffer.h"
#include "scene/scene.h"

#include <optional>
#include <span>
#include <vector>

namespace vkphong::render {

struct MeshRange {
    uint32_t firstIndex = 0;
    uint32_t indexCount = 0;
    int32_t vertexOffset = 0;
    bool twoSided = false;
    uint32_t primitive = PRIMITIVE_TRIANGLES;  // shared.h's PRIMITIVE_*, from scene::Mesh::primitive
    uint32_t perPrimitive = 3;                 // indices per primitive: 3, 2 or 1
    uint64_t primitiveCount() const { return indexCount / perPrimitive; }
};

class SceneBuffers {
public:
    SceneBuffers(const gpu::Device& device, const scene::Scene& scene);

    // Rewrites the material buffer in place (same count), e.g. from UI colour edits.
    void updateMaterials(std::span<const scene::Material> materials);

    const gpu::Buffer& vertices() const { return vertices_; }
    const gpu::Buffer& indices() const { return indices_; }
    const gpu::Buffer& materials() const { return materials_; }
    const MeshRange& mesh(uint32_t index) const { return ranges_.at(index); }
    // The texture (index into Scene::textures) of material `index`, if it has one.
    std::optional<uint32_t> texture(uint32_t material) const { return textures_.at(material); }

private:
    std::vector<MeshRange> ranges_;
    std::vector<std::optional<uint32_t>> textures_;  // by material
    gpu::Buffer vertices_;
    gpu::Buffer indices_;
    gpu::Buffer materials_;
};

}  // namespace vkphong::render
