#include "obj/obj_mesh.h"

#include "io/input_file.h"
#include "obj/obj_simple_parse.h"
#include "obj/obj_text_check.h"
#include "obj/obj_triangulate.h"
#include "obj/shared_vertices.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vkphong::import {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
    throw std::runtime_error(path.string() + ": " + what);
}

std::string trimmed(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    return text;
}

// Below this ratio of twice the area to the squared perimeter a face is a line or a
// point as far as float positions tell: rounding, not area.
constexpr double kFlatRatio = 1e-12;

bool hasArea(const glm::dvec3& newell, double perimeter) {
    return glm::length(newell) > kFlatRatio * perimeter * perimeter;
}

// tinyobjloader skips faces of fewer than three corners with this warning.
std::size_t shortFaces(const std::string& warnings) {
    std::size_t count = 0;
    for (std::size_t at = warnings.find("Degenerated face"); at != std::string::npos;
         at = warnings.find("Degenerated face", at + 1)) {
        ++count;
    }
    return count;
}

// Repairs, triangulates and indexes the faces, each into its group's mesh.
class ObjBuilder {
public:
    ObjBuilder(const std::filesystem::path& path, const ObjData& data, const std::function<int(int)>& groupOf)
        : path_(path), attrib_(data.attrib), groupOf_(groupOf), repaired_(data.attrib.normals.size() / 3) {
        out_.droppedFaces = shortFaces(data.warnings);
        // The first group is sized for the whole file (most files have one material):
        // about one vertex per position, normal or texture coordinate, whichever are most.
        const tinyobj::attrib_t& a = data.attrib;
        firstGroupVertices_ = std::max({a.vertices.size() / 3, a.normals.size() / 3, a.texcoords.size() / 2});
        firstGroupCorners_ = 3 * objTriangleCount(data);
    }

    ObjMeshes run(const std::vector<tinyobj::shape_t>& shapes) {
        for (const tinyobj::shape_t& shape : shapes) {
            const tinyobj::mesh_t& m = shape.mesh;
            std::size_t offset = 0;
            for (std::size_t f = 0; f < m.num_face_vertices.size(); ++f) {
                const std::size_t n = m.num_face_vertices[f];
                addFace(std::span(m.indices).subspan(offset, n), f < m.material_ids.size() ? m.material_ids[f] : -1);
                offset += n;
            }
        }
        for (Group& g : groups_) {
            scene::Mesh mesh = g.vertices.take();
            mesh.twoSided = true;  // docs/scene_format.md: OBJ faces are drawn from both sides
            if (!mesh.indices.empty()) out_.groups.push_back({g.key, std::move(mesh)});
        }
        return std::move(out_);
    }

private:
    struct Group {
        int key;
        SharedVertices vertices;
    };

    void addFace(std::span<const tinyobj::index_t> corners, int material) {
        collectCorners(corners);
        double perimeter = 0.0;
        for (std::size_t i = 0; i < positions_.size(); ++i) {
            perimeter += glm::length(positions_[(i + 1) % positions_.size()] - positions_[i]);
        }
        const glm::dvec3 newell = positions_.size() >= 3 ? newellNormal(positions_) : glm::dvec3(0.0);
        if (!hasArea(newell, perimeter)) {
            ++out_.droppedFaces;
            return;
        }
        const glm::vec3 faceNormal = glm::vec3(glm::normalize(newell));
        const std::uint32_t group = groupFor(material);
        if (positions_.size() == 3) {
            addCorners(group, {0, 1, 2}, faceNormal);  // its one triangle is the face: it has area
            return;
        }
        for (const CornerTriangle& t : clipper_.triangulate(positions_, newell)) {
            addTriangle(group, t, faceNormal, perimeter);
        }
    }

    // The face's corners and positions, a corner at the position of the one before it
    // left out (so "f 1 2 2 3" is the triangle 1 2 3).
    void collectCorners(std::span<const tinyobj::index_t> corners) {
        corners_.clear();
        positions_.clear();
        for (const tinyobj::index_t& c : corners) {
            const glm::dvec3 p = position(c.vertex_index);
            if (!positions_.empty() && p == positions_.back()) continue;
            corners_.push_back(c);
            positions_.push_back(p);
        }
        while (positions_.size() > 1 && positions_.back() == positions_.front()) {
            corners_.pop_back();
            positions_.pop_back();
        }
    }

    // A triangle of a polygon may be flat where the polygon has a straight corner; the
    // polygon's area is in its other triangles.
    void addTriangle(std::uint32_t group, const CornerTriangle& t, const glm::vec3& faceNormal, double perimeter) {
        const glm::dvec3 n = glm::cross(positions_[t[1]] - positions_[t[0]], positions_[t[2]] - positions_[t[0]]);
        if (hasArea(n, perimeter)) addCorners(group, t, faceNormal);
    }

    // A corner whose v/vt/vn indices an earlier corner of the group had is that corner's
    // vertex, unless the face's normal stands in for its vn: the cache skips the building
    // and the hash look-up (two cache misses each in a large mesh) for most corners.
    void addCorners(std::uint32_t group, const CornerTriangle& t, const glm::vec3& faceNormal) {
        SharedVertices& mesh = groups_[group].vertices;
        for (const std::uint32_t k : t) {
            const tinyobj::index_t& c = corners_[k];
            CornerCache& cached = cornerCache_[std::size_t(c.vertex_index) % cornerCache_.size()];
            if (cached.group == group && cached.v == c.vertex_index && cached.vt == c.texcoord_index &&
                cached.vn == c.normal_index) {
                mesh.repeat(cached.vertex);
                continue;
            }
            const std::uint32_t index = mesh.add(vertex(k, faceNormal));
            if (c.normal_index >= 0 && !repaired_[std::size_t(c.normal_index)]) {
                cached = {c.vertex_index, c.texcoord_index, c.normal_index, group, index};
            }
        }
    }

    scene::Vertex vertex(std::uint32_t k, const glm::vec3& faceNormal) {
        const tinyobj::index_t& c = corners_[k];
        scene::Vertex v;
        v.position = glm::vec3(positions_[k]);
        v.normal = c.normal_index >= 0 ? normal(c.normal_index, faceNormal) : faceNormal;
        if (c.texcoord_index >= 0) {
            const auto uv = fetch<2>(attrib_.texcoords, c.texcoord_index, "texture coordinate");
            v.uv = glm::vec2(uv[0], 1.0f - uv[1]);  // OBJ's v = 0 is the image's bottom row
        }
        if (!attrib_.colors.empty()) {
            const auto rgb = fetch<3>(attrib_.colors, c.vertex_index, "vertex colour");
            v.color = glm::vec4(glm::clamp(glm::vec3(rgb[0], rgb[1], rgb[2]), 0.0f, 1.0f), 1.0f);
        }
        return v;
    }

    // The unit normal vn `index`, or the face's where it has no direction.
    glm::vec3 normal(int index, const glm::vec3& faceNormal) {
        const auto n = fetch<3>(attrib_.normals, index, "normal", /*finite=*/false);
        const glm::vec3 v(n[0], n[1], n[2]);
        const float length = glm::length(v);
        if (std::isfinite(length) && length > 0.0f) return v / length;
        if (!repaired_[std::size_t(index)]) ++out_.repairedNormals;  // counted once however often used
        repaired_[std::size_t(index)] = true;
        return faceNormal;
    }

    glm::dvec3 position(int index) const {
        const auto p = fetch<3>(attrib_.vertices, index, "vertex");
        return {p[0], p[1], p[2]};
    }

    template <std::size_t N>
    std::array<float, N> fetch(const std::vector<tinyobj::real_t>& data, int index, const char* what,
                               bool finite = true) const {
        if (index < 0 || N * static_cast<std::size_t>(index) + N > data.size()) {
            fail(path_, std::string(what) + " index " + std::to_string(index + 1) + " out of range");
        }
        std::array<float, N> v{};
        for (std::size_t i = 0; i < N; ++i) {
            v[i] = float(data[N * std::size_t(index) + i]);
            if (finite && !std::isfinite(v[i])) {
                fail(path_, std::string(what) + " " + std::to_string(index + 1) + " is not finite");
            }
        }
        return v;
    }

    std::uint32_t groupFor(int material) {
        const int key = groupOf_(material);
        if (last_ < groups_.size() && groups_[last_].key == key) return static_cast<std::uint32_t>(last_);
        for (last_ = 0; last_ < groups_.size(); ++last_) {
            if (groups_[last_].key == key) return static_cast<std::uint32_t>(last_);
        }
        groups_.push_back({key, SharedVertices()});
        if (groups_.size() == 1) groups_.back().vertices.reserve(firstGroupVertices_, firstGroupCorners_);
        return static_cast<std::uint32_t>(last_);
    }

    // The vertex of a v/vt/vn triple in a group; direct-mapped by v index (faces of a
    // large mesh mostly reuse vertices of faces a few rows of it back).
    struct CornerCache {
        int v = -1, vt = -1, vn = -1;
        std::uint32_t group = UINT32_MAX;
        std::uint32_t vertex = 0;
    };

    const std::filesystem::path& path_;
    const tinyobj::attrib_t& attrib_;
    const std::function<int(int)>& groupOf_;
    std::vector<bool> repaired_;  // by vn index
    std::vector<Group> groups_;  // few: one per material
    std::size_t last_ = 0;       // the group of the face before, most likely this face's
    std::size_t firstGroupVertices_ = 0, firstGroupCorners_ = 0;  // what the first group reserves
    std::vector<tinyobj::index_t> corners_;
    std::vector<glm::dvec3> positions_;
    std::vector<CornerCache> cornerCache_ = std::vector<CornerCache>(1 << 16);  // 1.25 MiB
    EarClipper clipper_;
    ObjMeshes out_;
};

// tinyobjloader reads '\\' in an mtllib line as an escape ("maps\\a.mtl" as "mapsa.mtl"):
// doubled, each reaches the reader as written, for file_reference.h to resolve.
void keepMtllibBackslashes(std::string& text) {
    std::string out;
    std::size_t copied = 0;
    for (std::size_t at = text.find("mtllib"); at != std::string::npos; at = text.find("mtllib", at + 6)) {
        const std::size_t newline = text.rfind('\n', at), start = newline == std::string::npos ? 0 : newline + 1;
        if (text.find_first_not_of(" \t", start) != at) continue;  // not the line's keyword
        const std::size_t end = std::min(text.find('\n', at), text.size());
        for (std::size_t i = at; i < end; ++i) {
            if (text[i] != '\\') continue;
            out.append(text, copied, i + 1 - copied).push_back('\\');
            copied = i + 1;
        }
    }
    if (copied == 0) return;
    out.append(text, copied, std::string::npos);
    text = std::move(out);
}

}  // namespace

ObjData parseObj(const std::filesystem::path& path, tinyobj::MaterialReader* materials) {
    std::string bytes = io::readInputFile(path);
    ObjData data;
    if (parseSimpleObj(bytes, data)) return data;
    checkObjText(bytes, path);  // what tinyobjloader would read as another number
    keepMtllibBackslashes(bytes);
    data = ObjData();
    std::istringstream text(std::move(bytes));  // moved, not copied: the file can be large
    std::string errors;
    // Untriangulated: EarClipper does it right for concave faces. No default vertex
    // colours: white unless every vertex has one.
    if (!tinyobj::LoadObj(&data.attrib, &data.shapes, &data.materials, &data.warnings, &errors, &text, materials,
                          /*triangulate=*/false, /*default_vcols_fallback=*/false)) {
        fail(path, "cannot load OBJ: " + trimmed(errors));
    }
    for (const tinyobj::shape_t& shape : data.shapes) {
        std::size_t corners = 0;
        for (const unsigned char n : shape.mesh.num_face_vertices) corners += n;
        // tinyobjloader stores each face's corner count in a byte: past 255 it wraps.
        if (corners != shape.mesh.indices.size()) fail(path, "faces of more than 255 corners are not supported");
    }
    return data;
}

std::size_t objTriangleCount(const ObjData& data) {
    std::size_t triangles = 0;
    for (const tinyobj::shape_t& shape : data.shapes) {
        for (const unsigned char n : shape.mesh.num_face_vertices) triangles += n >= 3 ? n - 2u : 0u;
    }
    return triangles;
}

ObjMeshes buildObjMeshes(const std::filesystem::path& path, const ObjData& data,
                         const std::function<int(int)>& groupOf) {
    return ObjBuilder(path, data, groupOf).run(data.shapes);
}

std::vector<std::string> objWarnings(const std::filesystem::path& path, const ObjMeshes& meshes) {
    std::vector<std::string> out;
    const std::string file = path.string() + ": ";
    if (const std::size_t n = meshes.repairedNormals) {
        out.push_back(file + std::to_string(n) +
                      (n == 1 ? " vertex normal was zero or not finite and was replaced by its faces' normals"
                              : " vertex normals were zero or not finite and were replaced by their faces' normals"));
    }
    if (const std::size_t n = meshes.droppedFaces) {
        out.push_back(file + std::to_string(n) +
                      (n == 1 ? " face without area (repeated or collinear corners) was dropped"
                              : " faces without area (repeated or collinear corners) were dropped"));
    }
    return out;
}

void requireFaces(const std::filesystem::path& path, const ObjMeshes& meshes) {
    for (const ObjGroup& g : meshes.groups) {
        if (!g.mesh.indices.empty()) return;
    }
    fail(path, "no faces with area in the OBJ file");
}

}  // namespace vkphong::import
