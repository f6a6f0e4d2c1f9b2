// Vertex colours interpolated across the triangle (issue 20 problem 2), in every
// interpolation mode: each pixel is the barycentric mix of its triangle's corner
// colours, times kd N.L (here 1).
#include "compile_shader.h"
#include "gpu_environment.h"
#include "material_scene.h"

#include "glsl/glsl_compiler.h"

namespace vkphong::test {
namespace {

constexpr uint32_t kSize = 65;  // odd: the middle pixel's centre is the square's centre
const std::array<glm::vec4, 4> kRgbw{{{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 1}}};  // TL TR BR BL

// The colour linear interpolation gives at p: in TL-BL-BR below the diagonal y = -x,
// in TL-BR-TR above it.
glm::vec3 interpolated(glm::vec2 p) {
    const bool lower = p.y < -p.x;
    const std::array<int, 3> corner = lower ? std::array{0, 3, 2} : std::array{0, 2, 1};
    const glm::vec2 a = kCorners[corner[0]], b = kCorners[corner[1]], c = kCorners[corner[2]];
    const auto cross = [](glm::vec2 u, glm::vec2 v) { return u.x * v.y - u.y * v.x; };
    const float area = cross(b - a, c - a);
    const float wb = cross(p - a, c - a) / area, wc = cross(b - a, p - a) / area;
    return glm::vec3(kRgbw[corner[0]]) * (1.0f - wb - wc) + glm::vec3(kRgbw[corner[1]]) * wb +
           glm::vec3(kRgbw[corner[2]]) * wc;
}

class VertexColors : public ValidatedTest {};

TEST_F(VertexColors, areInterpolatedAcrossEachTriangleInEveryMode) {
    const scene::Scene s = squareScene({square(0.0f, kRgbw)}, {diffuseOnly(glm::vec3(1.0f))});
    for (const auto interpolation :
         {render::Interpolation::Phong, render::Interpolation::Gouraud, render::Interpolation::Flat}) {
        const Pixels p = renderScene(s, {.width = kSize, .height = kSize, .interpolation = interpolation});
        const std::string mode = "interpolation " + std::to_string(uint32_t(interpolation));
        // The centre lies on the diagonal: the mean of its two ends, red and blue.
        EXPECT_TRUE(near(p.center(), toUnorm8(glm::vec3(0.5f, 0.0f, 0.5f)))) << mode;
        for (const glm::uvec2 at : {glm::uvec2(10, 50), glm::uvec2(50, 10), glm::uvec2(20, 30), glm::uvec2(40, 28)})
            EXPECT_TRUE(near(p.at(at.x, at.y), toUnorm8(interpolated(worldAt(at.x, at.y, kSize))))) << mode << " at "
                                                                                                  << at.x << "," << at.y;
    }
}

TEST_F(VertexColors, flatLightsWithTheFaceNormalAndKeepsTheInterpolatedColour) {
    // Vertex normals tilted away from the light: only the face's own normal (+z) gives N.L = 1.
    scene::Mesh mesh = square(0.0f, kRgbw);
    for (scene::Vertex& v : mesh.vertices) v.normal = glm::normalize(glm::vec3(v.position.x, v.position.y, 1.0f));
    const scene::Scene s = squareScene({mesh}, {diffuseOnly(glm::vec3(1.0f))});
    const Pixels p = renderScene(s, {.width = kSize, .height = kSize, .interpolation = render::Interpolation::Flat});
    for (const glm::uvec2 at : {glm::uvec2(10, 50), glm::uvec2(50, 10), glm::uvec2(12, 12), glm::uvec2(52, 52)})
        EXPECT_TRUE(near(p.at(at.x, at.y), toUnorm8(interpolated(worldAt(at.x, at.y, kSize))))) << at.x << "," << at.y;
}

TEST_F(VertexColors, theTemplatesInterpolateThemAsTheBuiltInShadersDo) {
    const scene::Scene s = squareScene({square(0.0f, kRgbw)}, {diffuseOnly(glm::vec3(1.0f))});
    RenderRequest templates{.width = kSize, .height = kSize};
    templates.shaders = {compileGlslFileOrThrow(glsl::builtinShaderDir() / "template.vert"),
                         compileGlslFileOrThrow(glsl::builtinShaderDir() / "template.frag"),
                         std::vector<uint32_t>{LOCATION_POSITION, LOCATION_NORMAL, LOCATION_TEXCOORD, LOCATION_COLOR}};
    EXPECT_EQ(renderScene(s, templates).rgba, renderScene(s, {.width = kSize, .height = kSize}).rgba);
}

}  // namespace
}  // namespace vkphong::test
