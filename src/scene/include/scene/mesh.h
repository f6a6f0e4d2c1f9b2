// Triangle meshes as plain CPU data: what the renderer uploads, and what the scene
// names with "mesh". Counter-clockwise triangles seen from outside are front faces.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string_view>
#include <vector>

namespace vkphong::scene {

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;          // unit length
    glm::vec2 uv{0.0f};        // TEXCOORD_0: (0, 0) is the image's top-left corner, as in glTF
    glm::vec3 color{1.0f};     // COLOR_0 or OBJ vertex colour, linear RGB; multiplies kd
};

struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;  // triangle list
    bool twoSided = false;  // drawn from both sides (the plane); closed meshes are not
};

// Unit cube centred at the origin, side 1, one flat normal per face (24 vertices).
Mesh makeBox();
// Unit square in the xz plane centred at the origin, normal +y, two-sided.
Mesh makePlane();
// Sphere of radius 0.5 centred at the origin, smooth normals.
Mesh makeSphere(int slices = 48, int stacks = 24);
// Cylinder of radius 0.5 and height 1 along y centred at the origin: smooth side,
// flat caps.
Mesh makeCylinder(int slices = 48);

// The built-in mesh of that name (box, plane, sphere, cylinder), or nothing.
std::optional<Mesh> builtinMesh(std::string_view name);

}  // namespace vkphong::scene
