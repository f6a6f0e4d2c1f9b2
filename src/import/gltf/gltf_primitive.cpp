#include "gltf/gltf_primitive.h"

#include "io/huge_pages.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace vkphong::import {
namespace {

std::size_t cornerCount(const AccessorReader& reader, const tinygltf::Primitive& p) {
    if (p.indices >= 0) return reader.count(p.indices);
    const auto position = p.attributes.find("POSITION");
    return position == p.attributes.end() ? 0 : reader.count(position->second);
}

// The triangle list a strip or fan makes of `corners`, in the specification's windings:
// a strip's triangle i is (i, i+1, i+2) for even i and (i, i+2, i+1) for odd i; a fan's
// is (i+1, i+2, 0).
std::vector<std::uint32_t> stripOrFanTriangles(const std::vector<std::uint32_t>& corners, int mode) {
    std::vector<std::uint32_t> out;
    for (std::size_t i = 0; i + 2 < corners.size(); ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            const std::size_t odd = i % 2;
            out.insert(out.end(), {corners[i], corners[i + 1 + odd], corners[i + 2 - odd]});
        } else {
            out.insert(out.end(), {corners[i + 1], corners[i + 2], corners[0]});
        }
    }
    return out;
}

// The triangles the mode makes of `corners`, less those with a repeated corner. A
// triangle list is filtered in place: a million triangles' indices are 12 MiB, and
// memory first touched (page faults) costs more here than the pass over it.
std::vector<std::uint32_t> drawnTriangles(std::vector<std::uint32_t> corners, int mode) {
    std::vector<std::uint32_t> t = mode == TINYGLTF_MODE_TRIANGLES ? std::move(corners) : stripOrFanTriangles(corners, mode);
    std::size_t kept = 0;
    for (std::size_t i = 0; i + 2 < t.size(); i += 3) {
        if (t[i] != t[i + 1] && t[i + 1] != t[i + 2] && t[i] != t[i + 2]) {
            t[kept] = t[i];
            t[kept + 1] = t[i + 1];
            t[kept + 2] = t[i + 2];
            kept += 3;
        }
    }
    t.resize(kept);
    return t;
}

// A primitive's vertex attributes, each as long as `positions` or empty (absent).
struct Attributes {
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> uvs, uvs1;  // TEXCOORD_0 and _1; absent: (0, 0)
    std::vector<glm::vec4> colors;     // absent: white
    std::vector<glm::vec4> tangents;   // absent: 0 (none)

    scene::Vertex vertex(std::uint32_t v, const glm::vec3& normal) const {
        scene::Vertex out{positions[v], normal};
        if (!uvs.empty()) out.uv = uvs[v];
        if (!uvs1.empty()) out.uv1 = uvs1[v];
        if (!colors.empty()) out.color = colors[v];
        if (!tangents.empty()) out.tangent = tangents[v];
        return out;
    }
};

glm::vec3 faceNormal(const std::vector<glm::vec3>& p, const std::uint32_t* t) {
    return glm::cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]);
}

bool usable(const glm::vec3& n) { return std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z) && glm::length(n) > 0.0f; }

// Each triangle its own three vertices with its face normal.
scene::Mesh flatMesh(const Attributes& a, const std::vector<std::uint32_t>& triangles) {
    scene::Mesh mesh;
    mesh.indices.reserve(triangles.size());
    mesh.vertices.reserve(triangles.size());
    for (std::size_t t = 0; t < triangles.size(); t += 3) {
        const glm::vec3 n = faceNormal(a.positions, &triangles[t]);
        if (!usable(n)) continue;
        for (std::size_t k = 0; k < 3; ++k) {
            mesh.indices.push_back(static_cast<std::uint32_t>(mesh.vertices.size()));
            mesh.vertices.push_back(a.vertex(triangles[t + k], glm::normalize(n)));
        }
    }
    return mesh;
}

// Each vertex's sum of the unit normals of the triangles around it.
std::vector<glm::vec3> faceNormalSums(const std::vector<glm::vec3>& positions,
                                      const std::vector<std::uint32_t>& triangles) {
    std::vector<glm::vec3> sums(positions.size(), glm::vec3(0.0f));
    for (std::size_t t = 0; t < triangles.size(); t += 3) {
        const glm::vec3 n = faceNormal(positions, &triangles[t]);
        if (usable(n)) {
            for (std::size_t k = 0; k < 3; ++k) sums[triangles[t + k]] += glm::normalize(n);
        }
    }
    return sums;
}

// The vertices `elements` use, in first-use order, each with normalOf(v); the
// elements' indices are rewritten in place to become the mesh's.
template <typename NormalOf>
scene::Mesh remappedMesh(const Attributes& a, std::vector<std::uint32_t> elements, NormalOf normalOf) {
    scene::Mesh mesh;
    mesh.vertices.reserve(std::min(a.positions.size(), elements.size()));
    io::adviseHugePages(mesh.vertices);
    constexpr auto kUnused = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> remap(a.positions.size(), kUnused);
    for (std::uint32_t& corner : elements) {
        const std::uint32_t v = corner;
        if (remap[v] == kUnused) {
            remap[v] = static_cast<std::uint32_t>(mesh.vertices.size());
            mesh.vertices.push_back(a.vertex(v, normalOf(v)));
        }
        corner = remap[v];
    }
    mesh.indices = std::move(elements);
    return mesh;
}

// The triangles' vertices with the file's normals, normalised.
PrimitiveMesh smoothMesh(const Attributes& a, std::vector<std::uint32_t> triangles) {
    // Only a file normal that is zero or not finite needs the face normals: most files
    // have none, and for a million triangles the sums cost a tenth of the import. They
    // are summed before the indices are rewritten.
    std::vector<glm::vec3> sums;
    if (!std::all_of(a.normals.begin(), a.normals.end(), usable)) sums = faceNormalSums(a.positions, triangles);
    PrimitiveMesh out;
    out.mesh = remappedMesh(a, std::move(triangles), [&](std::uint32_t v) {
        glm::vec3 n = a.normals[v];
        if (!usable(n)) {
            ++out.repairedNormals;
            n = usable(sums[v]) ? sums[v] : glm::vec3(0.0f, 0.0f, 1.0f);
        }
        return glm::normalize(n);
    });
    return out;
}

// The line list a LINES, LINE_LOOP or LINE_STRIP primitive makes of `corners`: pairs,
// or each corner joined to the next (and a loop's last back to the first).
std::vector<std::uint32_t> lineList(std::vector<std::uint32_t> corners, int mode) {
    if (mode == TINYGLTF_MODE_LINE) {
        corners.resize(corners.size() / 2 * 2);  // a lone last corner is no line
        return corners;
    }
    std::vector<std::uint32_t> out;
    for (std::size_t i = 0; i + 1 < corners.size(); ++i) out.insert(out.end(), {corners[i], corners[i + 1]});
    if (mode == TINYGLTF_MODE_LINE_LOOP && corners.size() > 2) out.insert(out.end(), {corners.back(), corners.front()});
    return out;
}

// Points and lines have no face: each vertex keeps the file's normal, or 0 (the renderer
// lights them without one).
scene::Mesh pointOrLineMesh(const Attributes& a, std::vector<std::uint32_t> corners, int mode) {
    scene::Mesh mesh = remappedMesh(a, mode == TINYGLTF_MODE_POINTS ? std::move(corners) : lineList(std::move(corners), mode),
                                    [&](std::uint32_t v) {
                                        if (a.normals.empty() || !usable(a.normals[v])) return glm::vec3(0.0f);
                                        return glm::normalize(a.normals[v]);
                                    });
    mesh.primitive = mode == TINYGLTF_MODE_POINTS ? scene::Primitive::Points : scene::Primitive::Lines;
    return mesh;
}

// The optional attribute `name` read with `read`, which must give one element per vertex.
template <typename Read>
auto optionalAttribute(const AccessorReader& reader, const tinygltf::Primitive& p, const std::string& name,
                       std::size_t vertices, const std::string& where, Read read) {
    decltype(read(0, where)) out;
    const auto found = p.attributes.find(name);
    if (found == p.attributes.end()) return out;
    const std::string at = where + ".attributes." + name;
    out = read(found->second, at);
    if (out.size() != vertices) {
        throw std::runtime_error(reader.file() + ": " + at + ": accessors[" + std::to_string(found->second) + "]: " +
                                 std::to_string(out.size()) + " elements for " + std::to_string(vertices) + " positions");
    }
    return out;
}

}  // namespace

bool isTriangleMode(int mode) {
    return mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_TRIANGLE_STRIP || mode == TINYGLTF_MODE_TRIANGLE_FAN;
}

std::size_t triangleCount(const AccessorReader& reader, const tinygltf::Primitive& p) {
    const std::size_t corners = cornerCount(reader, p);
    switch (p.mode) {
    case TINYGLTF_MODE_POINTS: return corners;
    case TINYGLTF_MODE_LINE: return corners / 2;
    case TINYGLTF_MODE_LINE_LOOP:
    case TINYGLTF_MODE_LINE_STRIP: return corners;
    case TINYGLTF_MODE_TRIANGLES: return corners / 3;
    default: return corners >= 3 ? corners - 2 : 0;  // strips and fans
    }
}

namespace {

// A TRIANGLES list less the triangles with a corner past the vertices, counted in
// `dropped` (f3d and assimp draw the rest of such a file too); none left: nothing.
std::vector<std::uint32_t> validTriangles(const std::vector<std::uint32_t>& corners, std::size_t vertices,
                                          std::size_t& dropped) {
    std::vector<std::uint32_t> kept;
    for (std::size_t t = 0; t + 2 < corners.size(); t += 3) {
        if (corners[t] < vertices && corners[t + 1] < vertices && corners[t + 2] < vertices) {
            kept.insert(kept.end(), corners.begin() + std::ptrdiff_t(t), corners.begin() + std::ptrdiff_t(t + 3));
        } else {
            ++dropped;
        }
    }
    return kept;
}

// The primitive's corners: its indices, checked against the vertices, or 0..n-1. In a
// TRIANGLES primitive the triangles an index past the vertices spoils are dropped (see
// validTriangles) while some are left; otherwise such an index is refused.
std::vector<std::uint32_t> cornersOf(const AccessorReader& reader, const tinygltf::Primitive& p, std::size_t vertices,
                                     const std::string& where, std::size_t& dropped) {
    std::vector<std::uint32_t> corners;
    if (p.indices < 0) {
        corners.reserve(vertices);  // not resize(): GCC 12 warns falsely (-Wnull-dereference) on that
        for (std::size_t i = 0; i < vertices; ++i) corners.push_back(static_cast<std::uint32_t>(i));
        return corners;
    }
    corners = reader.indices(p.indices, where + ".indices");
    if (p.mode == TINYGLTF_MODE_TRIANGLES) {
        std::vector<std::uint32_t> kept = validTriangles(corners, vertices, dropped);
        if (!kept.empty()) return kept;
        dropped = 0;  // none left: refused below, naming the first bad index
    }
    for (std::size_t i = 0; i < corners.size(); ++i) {
        if (corners[i] >= vertices) {
            // Not the value read: a buffer may be any file's bytes (docs/limits.md).
            throw std::runtime_error(reader.file() + ": " + where + ".indices: accessors[" + std::to_string(p.indices) +
                                     "]: element " + std::to_string(i) + ": index out of range (" +
                                     std::to_string(vertices) + " vertices)");
        }
    }
    return corners;
}

Attributes attributesOf(const AccessorReader& reader, const tinygltf::Primitive& p, std::vector<glm::vec3> positions,
                        const std::string& where) {
    Attributes a;
    a.positions = std::move(positions);
    const std::size_t n = a.positions.size();
    const auto uv = [&](int accessor, const std::string& at) { return reader.vec2(accessor, at); };
    const auto normal = [&](int accessor, const std::string& at) { return reader.vec3(accessor, AccessorUse::Normal, at); };
    a.normals = optionalAttribute(reader, p, "NORMAL", n, where, normal);
    a.uvs = optionalAttribute(reader, p, "TEXCOORD_0", n, where, uv);
    a.uvs1 = optionalAttribute(reader, p, "TEXCOORD_1", n, where, uv);
    a.colors = optionalAttribute(reader, p, "COLOR_0", n, where,
                                 [&](int accessor, const std::string& at) { return reader.color(accessor, at); });
    a.tangents = optionalAttribute(reader, p, "TANGENT", n, where,
                                   [&](int accessor, const std::string& at) { return reader.tangent(accessor, at); });
    return a;
}

}  // namespace

PrimitiveMesh primitiveMesh(const AccessorReader& reader, const tinygltf::Primitive& p, const std::string& where) {
    const auto position = p.attributes.find("POSITION");
    if (position == p.attributes.end()) throw std::runtime_error(reader.file() + ": " + where + ".attributes: no POSITION");
    std::vector<glm::vec3> positions = reader.vec3(position->second, AccessorUse::Position, where + ".attributes.POSITION");
    std::size_t dropped = 0;
    std::vector<std::uint32_t> corners = cornersOf(reader, p, positions.size(), where, dropped);
    const Attributes a = attributesOf(reader, p, std::move(positions), where);
    if (!isTriangleMode(p.mode)) return {pointOrLineMesh(a, std::move(corners), p.mode), 0};
    std::vector<std::uint32_t> triangles = drawnTriangles(std::move(corners), p.mode);
    PrimitiveMesh out = a.normals.empty() ? PrimitiveMesh{flatMesh(a, triangles), 0} : smoothMesh(a, std::move(triangles));
    out.droppedTriangles = dropped;
    return out;
}

}  // namespace vkphong::import
