#include "scene_buffers.h"

#include "shared.h"

#include <stdexcept>

namespace vkphong::render {
namespace {

shader::GpuMaterial toGpu(const scene::Material& m) {
    return {glm::vec4(m.ke, 1.0f), glm::vec4(m.ka, m.kaFollowsKd ? 1.0f : 0.0f), glm::vec4(m.kd, 1.0f),
            glm::vec4(m.ks, m.shininess)};
}

std::vector<shader::GpuMaterial> toGpu(std::span<const scene::Material> materials) {
    std::vector<shader::GpuMaterial> out;
    for (const auto& m : materials) out.push_back(toGpu(m));
    if (out.empty()) out.push_back({});  // a storage buffer may not be empty
    return out;
}

}  // namespace

SceneBuffers::SceneBuffers(const gpu::Device& device, const scene::Scene& scene) {
    std::vector<scene::Vertex> vertices;
    std::vector<uint32_t> indices;
    for (const scene::Mesh& mesh : scene.meshes) {
        ranges_.push_back({static_cast<uint32_t>(indices.size()), static_cast<uint32_t>(mesh.indices.size()),
                           static_cast<int32_t>(vertices.size()), mesh.twoSided});
        vertices.insert(vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
        indices.insert(indices.end(), mesh.indices.begin(), mesh.indices.end());
    }
    vertices_ = gpu::makeBuffer(device, std::as_bytes(std::span(vertices)), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    indices_ = gpu::makeBuffer(device, std::as_bytes(std::span(indices)), VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    for (const scene::Material& m : scene.materials) textures_.push_back(m.texture);
    const auto materials = toGpu(scene.materials);
    materials_ = gpu::makeBuffer(device, std::as_bytes(std::span(materials)), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
}

void SceneBuffers::updateMaterials(std::span<const scene::Material> materials) {
    const auto gpu = toGpu(materials);
    const auto bytes = std::as_bytes(std::span(gpu));
    if (bytes.size() != materials_.size()) throw std::invalid_argument("material count changed");
    materials_.write(bytes);
}

}  // namespace vkphong::render
