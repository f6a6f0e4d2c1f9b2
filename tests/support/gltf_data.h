// Shared by the glTF tests: the files of tests/data/gltf and what a model's meshes hold.
#pragma once

#include "scene/scene.h"

#include <filesystem>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace vkphong::test {

inline std::filesystem::path gltfData(const std::string& name) {
    return std::filesystem::path(VKPHONG_TEST_DATA_DIR) / "gltf" / name;
}

// The mesh's triangles' corner positions, in index order.
inline std::vector<glm::vec3> corners(const scene::Mesh& mesh) {
    std::vector<glm::vec3> out;
    for (const std::uint32_t i : mesh.indices) out.push_back(mesh.vertices.at(i).position);
    return out;
}

// The mesh's vertex normals, in vertex order.
inline std::vector<glm::vec3> normals(const scene::Mesh& mesh) {
    std::vector<glm::vec3> out;
    for (const scene::Vertex& v : mesh.vertices) out.push_back(v.normal);
    return out;
}

}  // namespace vkphong::test
