// Meshes as plain CPU data: what the renderer uploads, and what the scene names with
// "mesh". Triangles, or the points and lines a model file can hold (glTF modes 0-3,
// OBJ `p` and `l`). Counter-clockwise triangles seen from outside are front faces.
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
    // COLOR_0 or the OBJ vertex colour, linear RGBA, interpolated across the face: rgb
    // multiplies kd (and ka where it follows kd), a multiplies the material's alpha.
    glm::vec4 color{1.0f};
    // TANGENT (glTF): xyz the unit tangent along +u, w the bitangent's sign (+1 or -1);
    // all 0 where the mesh brings none (a normal map then derives one per fragment).
    glm::vec4 tangent{0.0f};
    glm::vec2 uv1{0.0f};  // TEXCOORD_1, for a texture whose texCoord is 1
};

// What the indices list: triangles (3 each), lines (2 each) or points (1 each).
enum class Primitive { Triangles, Lines, Points };

struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;  // a list of `primitive`s
    Primitive primitive = Primitive::Triangles;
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
