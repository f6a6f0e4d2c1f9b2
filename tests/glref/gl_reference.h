// The reference the CLI contract names: the same scene drawn by OpenGL's
// fixed-function pipeline (Mesa's OSMesa, software, no window), so a test can
// compare vkphong's pixels with what a legacy GL program would show.
#pragma once

#include "scene/scene.h"

#include <cstdint>
#include <vector>

namespace vkphong::test {

// Draws `scene` (its current parameter values) with glLight/glMaterial lighting:
// GL_PROJECTION = gluPerspective, GL_MODELVIEW = gluLookAt * model, the scene's world
// lights (scene::worldLights: directional, point and spot, with GL's attenuation and
// spot parameters) placed under the view matrix alone (fixed in world space). With a
// positional light GL_SMOOTH: lit per vertex and interpolated, as fixed-function GL
// does; otherwise GL_FLAT. A material's colour texture is applied with GL_MODULATE,
// its texels as stored (what a linear scene samples), with the scene's filters and
// wraps, level 0 only (a texture with mipmaps throws). Returns RGBA8
// bytes, top row first, rows tightly packed. Throws std::runtime_error if OSMesa
// cannot make a context.
std::vector<std::uint8_t> renderFixedFunctionGl(const scene::Scene& scene, std::uint32_t width,
                                                std::uint32_t height);

}  // namespace vkphong::test
