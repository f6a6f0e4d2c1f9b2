// The scene's meshes and materials on the GPU: all meshes in one vertex and one
// index buffer, each mesh a range; materials in two storage buffers (GpuMaterial and
// GpuMaterialMaps) the shaders index with the push constant's material index.
#pragma once

#include "shared.h"

#include "gpu/buffer.h"
#include "scene/scene.h"

#include <algorithm>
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
    bool colored = false;     // some vertex's colour is not white: the draw reads vertex colours
    glm::vec3 centre{0.0f};   // of the mesh's bounds, object space (the blended draws' order)
};

// What the pipeline of a material's draws is specialised for.
struct MaterialState {
    uint32_t maps = 0;       // MAP_* of shaders/shared.h
    uint32_t alphaMode = 0;  // ALPHA_*
};

class SceneBuffers {
public:
    SceneBuffers(const gpu::Device& device, const scene::Scene& scene);

    // Rewrites the material buffer in place (same count), e.g. from UI colour edits.
    void updateMaterials(std::span<const scene::Material> materials);

    const gpu::Buffer& vertices() const { return vertices_; }
    const gpu::Buffer& indices() const { return indices_; }
    const gpu::Buffer& materials() const { return materials_; }
    const gpu::Buffer& materialMaps() const { return materialMaps_; }
    const MeshRange& mesh(uint32_t index) const { return ranges_.at(index); }
    const MaterialState& material(uint32_t material) const { return states_.at(material); }
    // Whether any material blends (the draws then need drawOrder's sort).
    bool anyBlended() const {
        return std::any_of(states_.begin(), states_.end(), [](const MaterialState& m) { return m.alphaMode == ALPHA_BLEND; });
    }

private:
    std::vector<MeshRange> ranges_;
    std::vector<MaterialState> states_;  // by material
    gpu::Buffer vertices_;
    gpu::Buffer indices_;
    gpu::Buffer materials_;
    gpu::Buffer materialMaps_;
};

}  // namespace vkphong::render
