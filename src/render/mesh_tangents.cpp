#include "mesh_tangents.h"

#include <glm/glm.hpp>

namespace vkphong::render {
namespace {

struct Directions {
    std::vector<glm::vec3> alongU, alongV;  // dP/du and dP/dv summed per vertex
};

// Each triangle's dP/du and dP/dv (solving e1 = dP/du du1 + dP/dv dv1, e2 likewise),
// added to its three vertices.
Directions sumDirections(const scene::Mesh& mesh, uint32_t texCoord) {
    Directions d{std::vector<glm::vec3>(mesh.vertices.size()), std::vector<glm::vec3>(mesh.vertices.size())};
    const auto uv = [&](uint32_t i) { return texCoord == 1 ? mesh.vertices[i].uv1 : mesh.vertices[i].uv; };
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        const glm::vec3 e1 = mesh.vertices[b].position - mesh.vertices[a].position;
        const glm::vec3 e2 = mesh.vertices[c].position - mesh.vertices[a].position;
        const glm::vec2 d1 = uv(b) - uv(a), d2 = uv(c) - uv(a);
        const float r = d1.x * d2.y - d2.x * d1.y;
        if (r == 0.0f) continue;  // no uv area: no direction
        const glm::vec3 u = (e1 * d2.y - e2 * d1.y) / r, v = (e2 * d1.x - e1 * d2.x) / r;
        for (const uint32_t i : {a, b, c}) {
            d.alongU[i] += u;
            d.alongV[i] += v;
        }
    }
    return d;
}

}  // namespace

bool lacksTangents(const scene::Mesh& mesh) {
    if (mesh.primitive != scene::Primitive::Triangles) return false;
    for (const scene::Vertex& v : mesh.vertices)
        if (v.tangent != glm::vec4(0.0f)) return false;
    return true;
}

std::vector<scene::Vertex> withTangents(const scene::Mesh& mesh, uint32_t texCoord) {
    const Directions d = sumDirections(mesh, texCoord);
    std::vector<scene::Vertex> out = mesh.vertices;
    for (std::size_t i = 0; i < out.size(); ++i) {
        const glm::vec3 n = out[i].normal;
        const glm::vec3 t = d.alongU[i] - n * glm::dot(n, d.alongU[i]);
        if (glm::dot(t, t) <= 0.0f || !std::isfinite(glm::dot(t, t))) continue;
        const glm::vec3 T = glm::normalize(t);
        const float w = glm::dot(glm::cross(n, T), -d.alongV[i]) < 0.0f ? -1.0f : 1.0f;
        out[i].tangent = glm::vec4(T, w);
    }
    return out;
}

}  // namespace vkphong::render
