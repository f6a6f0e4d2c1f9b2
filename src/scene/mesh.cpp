#include "scene/mesh.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vkphong::scene {
namespace {

std::uint32_t nextIndex(const Mesh& mesh) { return static_cast<std::uint32_t>(mesh.vertices.size()); }

void addTriangle(Mesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

// A square of side 1 with its centre at n/2 and normal n, spanned by u and v with
// cross(u, v) == n, so the corners in this order are counter-clockwise seen from the
// side n points to.
void addFace(Mesh& mesh, glm::vec3 n, glm::vec3 u, glm::vec3 v, glm::vec3 center) {
    const std::uint32_t first = nextIndex(mesh);
    for (const glm::vec2 corner : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
        mesh.vertices.push_back({center + 0.5f * (corner.x * u + corner.y * v), n});
    }
    addTriangle(mesh, first, first + 1, first + 2);
    addTriangle(mesh, first, first + 2, first + 3);
}

// The angle of slice j; x = cos, z = -sin so that angles grow counter-clockwise seen
// from +y.
glm::vec2 ringDirection(int j, int slices) {
    const double a = 2.0 * std::numbers::pi * j / slices;
    return {static_cast<float>(std::cos(a)), static_cast<float>(-std::sin(a))};
}

}  // namespace

Mesh makeBox() {
    const glm::vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    Mesh mesh;
    addFace(mesh, x, y, z, 0.5f * x);
    addFace(mesh, -x, z, y, -0.5f * x);
    addFace(mesh, y, z, x, 0.5f * y);
    addFace(mesh, -y, x, z, -0.5f * y);
    addFace(mesh, z, x, y, 0.5f * z);
    addFace(mesh, -z, y, x, -0.5f * z);
    return mesh;
}

Mesh makePlane() {
    Mesh mesh;
    addFace(mesh, glm::vec3(0, 1, 0), glm::vec3(0, 0, 1), glm::vec3(1, 0, 0), glm::vec3(0));
    mesh.twoSided = true;
    return mesh;
}

// Rings of latitude from the north pole (row 0) to the south pole (row `stacks`), each
// with slices + 1 vertices so the seam has its own column. The triangles that collapse
// at the poles are left out.
Mesh makeSphere(int slices, int stacks) {
    if (slices < 3 || stacks < 2) throw std::invalid_argument("makeSphere: needs slices >= 3, stacks >= 2");
    Mesh mesh;
    for (int i = 0; i <= stacks; ++i) {
        const double polar = std::numbers::pi * i / stacks;
        const auto y = static_cast<float>(std::cos(polar)), r = static_cast<float>(std::sin(polar));
        for (int j = 0; j <= slices; ++j) {
            const glm::vec2 d = ringDirection(j, slices);
            const glm::vec3 n = glm::normalize(glm::vec3(r * d.x, y, r * d.y));
            mesh.vertices.push_back({0.5f * n, n});
        }
    }
    const auto at = [slices](int i, int j) { return static_cast<std::uint32_t>(i * (slices + 1) + j); };
    for (int i = 0; i < stacks; ++i) {
        for (int j = 0; j < slices; ++j) {
            if (i > 0) addTriangle(mesh, at(i, j), at(i + 1, j), at(i, j + 1));
            if (i < stacks - 1) addTriangle(mesh, at(i, j + 1), at(i + 1, j), at(i + 1, j + 1));
        }
    }
    return mesh;
}

namespace {

void addCylinderSide(Mesh& mesh, int slices) {
    const std::uint32_t first = nextIndex(mesh);
    for (int j = 0; j <= slices; ++j) {
        const glm::vec2 d = ringDirection(j, slices);
        const glm::vec3 n(d.x, 0.0f, d.y);
        mesh.vertices.push_back({glm::vec3(0.5f * d.x, -0.5f, 0.5f * d.y), n});
        mesh.vertices.push_back({glm::vec3(0.5f * d.x, 0.5f, 0.5f * d.y), n});
    }
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(slices); ++j) {
        const std::uint32_t bottom = first + 2 * j, top = bottom + 1;
        addTriangle(mesh, bottom, bottom + 2, top);
        addTriangle(mesh, bottom + 2, top + 2, top);
    }
}

// A fan around the cap's centre; `up` is +1 for the top cap and -1 for the bottom.
void addCylinderCap(Mesh& mesh, int slices, float up) {
    const glm::vec3 n(0.0f, up, 0.0f);
    const std::uint32_t center = nextIndex(mesh);
    mesh.vertices.push_back({0.5f * n, n});
    for (int j = 0; j < slices; ++j) {
        const glm::vec2 d = ringDirection(j, slices);
        mesh.vertices.push_back({glm::vec3(0.5f * d.x, 0.5f * up, 0.5f * d.y), n});
    }
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(slices); ++j) {
        const std::uint32_t a = center + 1 + j;
        const std::uint32_t b = center + 1 + (j + 1) % static_cast<std::uint32_t>(slices);
        if (up > 0) addTriangle(mesh, center, a, b);
        else addTriangle(mesh, center, b, a);
    }
}

}  // namespace

Mesh makeCylinder(int slices) {
    if (slices < 3) throw std::invalid_argument("makeCylinder: needs slices >= 3");
    Mesh mesh;
    addCylinderSide(mesh, slices);
    addCylinderCap(mesh, slices, 1.0f);
    addCylinderCap(mesh, slices, -1.0f);
    return mesh;
}

std::optional<Mesh> builtinMesh(std::string_view name) {
    if (name == "box") return makeBox();
    if (name == "plane") return makePlane();
    if (name == "sphere") return makeSphere();
    if (name == "cylinder") return makeCylinder();
    return std::nullopt;
}

}  // namespace vkphong::scene
