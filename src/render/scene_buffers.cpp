#include "render/scene_buffers.h"

#include "mesh_tangents.h"
#include "render/material_maps.h"

#include "gpu/memory.h"
#include "io/huge_pages.h"

#include "shared.h"

#include <algorithm>
#include <stdexcept>

namespace vkphong::render {
namespace {

shader::GpuMaterial toGpu(const scene::Material& m) {
    return {glm::vec4(m.ke, 1.0f), glm::vec4(m.ka, m.kaFollowsKd ? 1.0f : 0.0f), glm::vec4(m.kd, 1.0f),
            glm::vec4(m.ks, m.shininess)};
}

template <typename Gpu, typename Convert>
std::vector<Gpu> allToGpu(std::span<const scene::Material> materials, Convert convert) {
    std::vector<Gpu> out;
    for (const auto& m : materials) out.push_back(convert(m));
    if (out.empty()) out.push_back({});  // a storage buffer may not be empty
    return out;
}

std::vector<shader::GpuMaterial> toGpu(std::span<const scene::Material> materials) {
    return allToGpu<shader::GpuMaterial>(materials, [](const scene::Material& m) { return toGpu(m); });
}

std::vector<shader::GpuMaterialMaps> toGpuMaps(std::span<const scene::Material> materials) {
    return allToGpu<shader::GpuMaterialMaps>(materials, [](const scene::Material& m) { return render::toGpuMaps(m); });
}

// The uv set tangents are made from, when some material has a normal map (the first's):
// a mesh's tangents serve every material it is drawn with.
std::optional<uint32_t> normalMapTexCoord(std::span<const scene::Material> materials) {
    for (const scene::Material& m : materials)
        if (m.normalMap) return m.normalMap->texCoord;
    return std::nullopt;
}

// The mesh's range in the shared buffers, what it lists, whether it has vertex colours,
// its bounds' centre.
MeshRange rangeOf(const scene::Mesh& mesh, std::size_t firstIndex, std::size_t vertexOffset) {
    MeshRange range{static_cast<uint32_t>(firstIndex), static_cast<uint32_t>(mesh.indices.size()),
                    static_cast<int32_t>(vertexOffset), mesh.twoSided};
    if (mesh.primitive == scene::Primitive::Lines) range.primitive = PRIMITIVE_LINES, range.perPrimitive = 2;
    if (mesh.primitive == scene::Primitive::Points) range.primitive = PRIMITIVE_POINTS, range.perPrimitive = 1;
    if (mesh.vertices.empty()) return range;
    glm::vec3 lo = mesh.vertices[0].position, hi = lo;
    for (const scene::Vertex& v : mesh.vertices) {
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
        range.colored = range.colored || v.color != glm::vec4(1.0f);
    }
    range.centre = 0.5f * (lo + hi);
    return range;
}

}  // namespace

SceneBuffers::SceneBuffers(const gpu::Device& device, const scene::Scene& scene) {
    std::size_t vertexCount = 0, indexCount = 0;
    for (const scene::Mesh& mesh : scene.meshes) {
        ranges_.push_back(rangeOf(mesh, indexCount, vertexCount));
        vertexCount += mesh.vertices.size();
        indexCount += mesh.indices.size();
    }
    // Each mesh is copied straight into the mapped buffers, not gathered in a vector
    // first: for a model of a million triangles that copy was tens of MiB more peak
    // memory and first-touch page faults, which this VM is slow at (docs/performance.md).
    const std::string meshes = " of " + std::to_string(scene.meshes.size()) + " meshes";
    vertices_ = gpu::allocateFor("the vertex buffer (" + std::to_string(vertexCount) + " vertices" + meshes + ")", [&] {
        return gpu::Buffer(device, std::max<std::size_t>(vertexCount * sizeof(scene::Vertex), 16),
                           VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    });
    indices_ = gpu::allocateFor("the index buffer (" + std::to_string(indexCount / 3) + " triangles" + meshes + ")", [&] {
        return gpu::Buffer(device, std::max<std::size_t>(indexCount * sizeof(uint32_t), 16),
                           VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    });
    // On a CPU device the mapped memory is ordinary process memory, first written here;
    // elsewhere the hint is refused, harmlessly.
    io::adviseHugePages(vertices_.data(), vertexCount * sizeof(scene::Vertex));
    io::adviseHugePages(indices_.data(), indexCount * sizeof(uint32_t));
    const std::optional<uint32_t> normalTexCoord = normalMapTexCoord(scene.materials);
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
        const scene::Mesh& mesh = scene.meshes[i];
        const std::size_t at = ranges_[i].vertexOffset * sizeof(scene::Vertex);
        if (normalTexCoord && lacksTangents(mesh)) {
            const std::vector<scene::Vertex> tangents = withTangents(mesh, *normalTexCoord);
            vertices_.write(std::as_bytes(std::span(tangents)), at);
        } else {
            vertices_.write(std::as_bytes(std::span(mesh.vertices)), at);
        }
        indices_.write(std::as_bytes(std::span(mesh.indices)), ranges_[i].firstIndex * sizeof(uint32_t));
    }
    for (const scene::Material& m : scene.materials) states_.push_back({mapBits(m), alphaModeOf(m)});
    const auto materials = toGpu(scene.materials);
    materials_ = gpu::makeBuffer(device, std::as_bytes(std::span(materials)), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    const auto maps = toGpuMaps(scene.materials);
    materialMaps_ = gpu::makeBuffer(device, std::as_bytes(std::span(maps)), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
}

void SceneBuffers::updateMaterials(std::span<const scene::Material> materials) {
    const auto gpu = toGpu(materials);
    const auto bytes = std::as_bytes(std::span(gpu));
    if (bytes.size() != materials_.size()) throw std::invalid_argument("material count changed");
    materials_.write(bytes);
    const auto maps = toGpuMaps(materials);
    materialMaps_.write(std::as_bytes(std::span(maps)));
}

}  // namespace vkphong::render
