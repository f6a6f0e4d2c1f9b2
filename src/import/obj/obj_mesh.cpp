#include "obj/obj_mesh.h"

#include "io/input_file.h"
#include "obj/obj_reader.h"
#include "obj/obj_triangulate.h"
#include "obj/shared_vertices.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vkphong::import {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
    throw std::runtime_error(path.string() + ": " + what);
}

// Below this ratio of twice the area to the squared perimeter a face is a line or a
// point as far as float positions tell: rounding, not area.
constexpr double kFlatRatio = 1e-12;

bool hasArea(const glm::dvec3& newell, double perimeter) {
    return glm::length(newell) > kFlatRatio * perimeter * perimeter;
}

// Repairs, triangulates and indexes the elements, each into its group's mesh.
class ObjBuilder {
public:
    ObjBuilder(const std::filesystem::path& path, const ObjData& data, const std::function<int(int)>& groupOf)
        : path_(path), data_(data), groupOf_(groupOf), repaired_(data.normals.size() / 3) {
        out_.droppedFaces = data.shortFaces;
        out_.droppedLines = data.shortLines;
        // The first group is sized for the whole file (most files have one material):
        // about one vertex per position, normal or texture coordinate, whichever are most.
        firstGroupVertices_ = std::max({data.positions.size() / 3, data.normals.size() / 3, data.texcoords.size() / 2});
        const ObjCounts counts = objCounts(data);
        firstGroupCorners_ = std::max({3 * counts.triangles, 2 * counts.segments, counts.points});
    }

    ObjMeshes run(bool facesOnly) {
        std::size_t offset = 0;
        for (std::size_t r = 0; r < data_.runs.size(); ++r) {
            const ObjRun& run = data_.runs[r];
            const bool skip = facesOnly && run.primitive != scene::Primitive::Triangles;
            for (std::size_t e = run.firstElement; e < runEnd(data_, r); ++e) {
                const std::span<const ObjCorner> corners(data_.corners.data() + offset, data_.counts[e]);
                offset += data_.counts[e];
                if (skip) {
                    ++out_.skippedElements;
                } else if (run.primitive == scene::Primitive::Triangles) {
                    addFace(corners, run.material);
                } else {
                    addPlain(corners, run);
                }
            }
        }
        for (Group& g : groups_) {
            scene::Mesh mesh = g.vertices.take();
            mesh.primitive = g.primitive;
            mesh.twoSided = true;  // docs/scene_format.md: OBJ faces are drawn from both sides
            if (!mesh.indices.empty()) out_.groups.push_back({g.key, std::move(mesh)});
        }
        return std::move(out_);
    }

private:
    struct Group {
        int key;
        scene::Primitive primitive;
        SharedVertices vertices;
    };

    // A polyline's consecutive pairs, or each point: the vertex of a corner is its
    // position, texture coordinate and colour, normal 0 (none: docs/scene_format.md).
    void addPlain(std::span<const ObjCorner> corners, const ObjRun& run) {
        SharedVertices& mesh = groups_[groupFor(run.material, run.primitive)].vertices;
        for (std::size_t k = 0; k < corners.size(); ++k) {
            const std::size_t times = run.primitive == scene::Primitive::Lines && k > 0 && k + 1 < corners.size() ? 2 : 1;
            for (std::size_t t = 0; t < times; ++t) mesh.add(plainVertex(corners[k]));  // a middle corner ends one and starts the next
        }
    }

    scene::Vertex plainVertex(const ObjCorner& c) const {
        const glm::dvec3 p = position(c.v);
        scene::Vertex v = attributes(c);
        v.position = glm::vec3(p);
        v.normal = glm::vec3(0.0f);
        return v;
    }

    void addFace(std::span<const ObjCorner> corners, int material) {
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
        const std::uint32_t group = groupFor(material, scene::Primitive::Triangles);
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
    void collectCorners(std::span<const ObjCorner> corners) {
        corners_.clear();
        positions_.clear();
        for (const ObjCorner& c : corners) {
            const glm::dvec3 p = position(c.v);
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
            const ObjCorner& c = corners_[k];
            CornerCache& cached = cornerCache_[std::size_t(c.v) % cornerCache_.size()];
            if (cached.group == group && cached.v == c.v && cached.vt == c.vt && cached.vn == c.vn) {
                mesh.repeat(cached.vertex);
                continue;
            }
            const std::uint32_t index = mesh.add(vertex(k, faceNormal));
            if (c.vn >= 0 && !repaired_[std::size_t(c.vn)]) cached = {c.v, c.vt, c.vn, group, index};
        }
    }

    scene::Vertex vertex(std::uint32_t k, const glm::vec3& faceNormal) {
        const ObjCorner& c = corners_[k];
        scene::Vertex v = attributes(c);
        v.position = glm::vec3(positions_[k]);
        v.normal = c.vn >= 0 ? normal(c.vn, faceNormal) : faceNormal;
        return v;
    }

    // A corner's texture coordinate and colour.
    scene::Vertex attributes(const ObjCorner& c) const {
        scene::Vertex v;
        if (c.vt >= 0) {
            const auto uv = fetch<2>(data_.texcoords, c.vt, "texture coordinate");
            v.uv = glm::vec2(uv[0], 1.0f - uv[1]);  // OBJ's v = 0 is the image's bottom row
        }
        if (!data_.colors.empty()) {
            const auto rgb = fetch<3>(data_.colors, c.v, "vertex colour");
            v.color = glm::vec4(glm::clamp(glm::vec3(rgb[0], rgb[1], rgb[2]), 0.0f, 1.0f), 1.0f);
        }
        return v;
    }

    // The unit normal vn `index`, or the face's where it has no direction.
    glm::vec3 normal(int index, const glm::vec3& faceNormal) {
        const auto n = fetch<3>(data_.normals, index, "normal", /*finite=*/false);
        const glm::vec3 v(n[0], n[1], n[2]);
        const float length = glm::length(v);
        if (std::isfinite(length) && length > 0.0f) return v / length;
        if (!repaired_[std::size_t(index)]) ++out_.repairedNormals;  // counted once however often used
        repaired_[std::size_t(index)] = true;
        return faceNormal;
    }

    glm::dvec3 position(int index) const {
        const auto p = fetch<3>(data_.positions, index, "vertex");
        return {p[0], p[1], p[2]};
    }

    template <std::size_t N>
    std::array<float, N> fetch(const std::vector<float>& data, int index, const char* what,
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

    std::uint32_t groupFor(int material, scene::Primitive primitive) {
        const int key = groupOf_(material);
        const auto isIt = [&](const Group& g) { return g.key == key && g.primitive == primitive; };
        if (last_ < groups_.size() && isIt(groups_[last_])) return static_cast<std::uint32_t>(last_);
        for (last_ = 0; last_ < groups_.size(); ++last_) {
            if (isIt(groups_[last_])) return static_cast<std::uint32_t>(last_);
        }
        groups_.push_back({key, primitive, SharedVertices()});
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
    const ObjData& data_;
    const std::function<int(int)>& groupOf_;
    std::vector<bool> repaired_;  // by vn index
    std::vector<Group> groups_;  // few: one per material
    std::size_t last_ = 0;       // the group of the face before, most likely this face's
    std::size_t firstGroupVertices_ = 0, firstGroupCorners_ = 0;  // what the first group reserves
    std::vector<ObjCorner> corners_;
    std::vector<glm::dvec3> positions_;
    std::vector<CornerCache> cornerCache_ = std::vector<CornerCache>(1 << 16);  // 1.25 MiB
    EarClipper clipper_;
    ObjMeshes out_;
};

}  // namespace

ObjData parseObj(const std::filesystem::path& path) { return readObj(io::readInputFile(path), path); }

ObjCounts objCounts(const ObjData& data) {
    ObjCounts out;
    std::size_t element = 0;
    for (std::size_t r = 0; r < data.runs.size(); ++r) {
        for (const std::size_t end = runEnd(data, r); element < end; ++element) {
            const std::size_t n = data.counts[element];
            if (data.runs[r].primitive == scene::Primitive::Triangles) out.triangles += n - 2;  // n >= 3: obj_reader.h
            if (data.runs[r].primitive == scene::Primitive::Lines) out.segments += n - 1;
            if (data.runs[r].primitive == scene::Primitive::Points) out.points += n;
        }
    }
    return out;
}

ObjMeshes buildObjMeshes(const std::filesystem::path& path, const ObjData& data,
                         const std::function<int(int)>& groupOf, bool facesOnly) {
    return ObjBuilder(path, data, groupOf).run(facesOnly);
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
    if (const std::size_t n = meshes.droppedLines) {
        out.push_back(file + std::to_string(n) + (n == 1 ? " line of one point was dropped" : " lines of one point were dropped"));
    }
    if (const std::size_t n = meshes.skippedElements) {
        out.push_back(file + std::to_string(n) + (n == 1 ? " l or p line is" : " l and p lines are") +
                      " not drawn in a scene's obj mesh (faces only; \"import\" the file to draw them)");
    }
    return out;
}

void requireElements(const std::filesystem::path& path, const ObjData& data, const ObjMeshes& meshes) {
    for (const ObjGroup& g : meshes.groups) {
        if (!g.mesh.indices.empty()) return;
    }
    const bool faces = data.shortFaces > 0 || std::any_of(data.runs.begin(), data.runs.end(), [](const ObjRun& r) {
        return r.primitive == scene::Primitive::Triangles;
    });
    fail(path, faces ? "no faces with area in the OBJ file" : "the OBJ file has no faces, lines or points");
}

}  // namespace vkphong::import
