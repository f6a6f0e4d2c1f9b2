// Wavefront OBJ through tinyobjloader, from text read safely: tinyobj's ParseFromFile
// would open the path itself (reading /dev/zero until memory runs out, blocking on a
// FIFO), and also each file mtllib names, whose materials vkphong never uses.
#include "mesh.h"

#include "io/input_file.h"

#include <tiny_obj_loader.h>

#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace vkphong::scene {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
    throw std::runtime_error(path.string() + ": " + what);
}

std::string trimmed(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    return text;
}

// Builds an indexed mesh from tinyobjloader's per-corner indices. Corners that carry
// a file normal are shared by (position, normal) pair; faces without normals get
// their own three vertices with the flat face normal.
class ObjBuilder {
public:
    ObjBuilder(const std::filesystem::path& path, const tinyobj::attrib_t& attrib)
        : path_(path), attrib_(attrib) {}

    void addFace(const std::array<tinyobj::index_t, 3>& corners) {
        std::array<glm::vec3, 3> p{};
        bool haveNormals = true;
        for (std::size_t k = 0; k < 3; ++k) {
            p[k] = fetch(attrib_.vertices, corners[k].vertex_index, "vertex");
            haveNormals = haveNormals && corners[k].normal_index >= 0;
        }
        if (haveNormals) {
            for (const tinyobj::index_t& c : corners) mesh_.indices.push_back(shared(c));
            return;
        }
        const glm::vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
        if (!(glm::length(n) > 0.0f)) return;  // degenerate: no area, no flat normal
        for (const glm::vec3& position : p) {
            mesh_.indices.push_back(static_cast<std::uint32_t>(mesh_.vertices.size()));
            mesh_.vertices.push_back({position, glm::normalize(n)});
        }
    }

    Mesh take() { return std::move(mesh_); }

private:
    glm::vec3 fetch(const std::vector<tinyobj::real_t>& data, int index, const char* what) const {
        if (index < 0 || 3 * static_cast<std::size_t>(index) + 2 >= data.size()) {
            fail(path_, std::string(what) + " index " + std::to_string(index + 1) + " out of range");
        }
        const std::size_t i = 3 * static_cast<std::size_t>(index);
        const glm::vec3 v(data[i], data[i + 1], data[i + 2]);
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
            fail(path_, std::string(what) + " " + std::to_string(index + 1) + " is not finite");
        }
        return v;
    }

    std::uint32_t shared(const tinyobj::index_t& c) {
        const auto key = std::make_pair(c.vertex_index, c.normal_index);
        if (const auto found = vertexOf_.find(key); found != vertexOf_.end()) return found->second;
        const glm::vec3 n = fetch(attrib_.normals, c.normal_index, "normal");
        if (!(glm::length(n) > 0.0f)) fail(path_, "normal " + std::to_string(c.normal_index + 1) + " is zero");
        const auto index = static_cast<std::uint32_t>(mesh_.vertices.size());
        mesh_.vertices.push_back({fetch(attrib_.vertices, c.vertex_index, "vertex"), glm::normalize(n)});
        vertexOf_.emplace(key, index);
        return index;
    }

    const std::filesystem::path& path_;
    const tinyobj::attrib_t& attrib_;
    Mesh mesh_;
    std::map<std::pair<int, int>, std::uint32_t> vertexOf_;
};

// What tinyobj parsed from one file.
struct ObjData {
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
};

ObjData parseObj(const std::filesystem::path& path) {
    std::istringstream text(io::readInputFile(path));
    ObjData data;
    std::vector<tinyobj::material_t> materials;
    std::string warnings, errors;
    // No MaterialReader: mtllib lines are skipped. usemtl then names no known material,
    // so tinyobj does not start a new shape there; the builder walks every shape's faces
    // in file order, so the triangles are the same as with the materials read.
    if (!tinyobj::LoadObj(&data.attrib, &data.shapes, &materials, &warnings, &errors, &text, nullptr,
                          /*triangulate=*/true, /*default_vcols_fallback=*/false)) {
        fail(path, "cannot load OBJ: " + trimmed(errors));
    }
    return data;
}

// Triangles the fan triangulation makes of the faces, counted before any is built.
std::size_t triangleCount(const std::vector<tinyobj::shape_t>& shapes) {
    std::size_t triangles = 0;
    for (const tinyobj::shape_t& shape : shapes) {
        for (const unsigned char count : shape.mesh.num_face_vertices) triangles += count >= 3 ? count - 2u : 0u;
    }
    return triangles;
}

}  // namespace

Mesh loadObj(const std::filesystem::path& path, std::size_t maxTriangles) {
    const ObjData data = parseObj(path);
    if (const std::size_t triangles = triangleCount(data.shapes); triangles > maxTriangles) {
        fail(path, "at most " + std::to_string(maxTriangles) + " triangles per mesh are supported, got " +
                       std::to_string(triangles));
    }
    ObjBuilder builder(path, data.attrib);
    for (const tinyobj::shape_t& shape : data.shapes) {
        std::size_t offset = 0;
        for (const unsigned char count : shape.mesh.num_face_vertices) {
            // Triangulated already; a fan covers any polygon that was not.
            for (std::size_t k = 1; k + 1 < count; ++k) {
                const auto& idx = shape.mesh.indices;
                builder.addFace({idx.at(offset), idx.at(offset + k), idx.at(offset + k + 1)});
            }
            offset += count;
        }
    }
    Mesh mesh = builder.take();
    if (mesh.indices.empty()) fail(path, "no faces with area in the OBJ file");
    return mesh;
}

}  // namespace vkphong::scene
