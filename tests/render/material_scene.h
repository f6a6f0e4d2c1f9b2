// Scenes built in C++ for the vertex colour, material map and alpha probes: a square
// (-1..1 in x and y, at z = 0, facing +z) exactly filling a square frame seen face-on
// from z = 1 (a 90-degree field of view), lit by one white directional light.
#pragma once

#include "scene/scene.h"

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace vkphong::test {

// The square's corners, top-left first, clockwise on screen: TL, TR, BR, BL (uv (0, 0)
// at the top-left, as glTF has it). Triangles TL-BL-BR and TL-BR-TR: the diagonal runs
// from TL to BR.
inline constexpr std::array<glm::vec2, 4> kCorners{{{-1, 1}, {1, 1}, {1, -1}, {-1, -1}}};

// The square at depth z, its corners coloured as given (white by default).
scene::Mesh square(float z = 0.0f, const std::array<glm::vec4, 4>& colors = {glm::vec4(1), glm::vec4(1), glm::vec4(1),
                                                                              glm::vec4(1)});

// A scene drawing `meshes[i]` with `materials[i]` in list order, lit from `toLight` with
// intensity 1 and ambient La, the camera at z = 1 looking at the origin.
scene::Scene squareScene(std::vector<scene::Mesh> meshes, std::vector<scene::Material> materials,
                         glm::vec3 toLight = {0, 0, 1}, float La = 0.0f);

// A UNORM (not sRGB) texture of w x h texels, rows top first, nearest filters, no mipmaps.
scene::Texture texture(uint32_t w, uint32_t h, const std::vector<glm::u8vec4>& texels);

// A material lit only by kd (ka, ke, ks 0).
scene::Material diffuseOnly(glm::vec3 kd);

// The world point at the centre of pixel (x, y) of a size x size image of the square.
glm::vec2 worldAt(uint32_t x, uint32_t y, uint32_t size);

}  // namespace vkphong::test
