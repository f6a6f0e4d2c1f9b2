// docs/cli.md's promise for --samples 1: a scene of boxes lit by directional lights is
// drawn, pixel for pixel up to edge rasterisation, as OpenGL's fixed-function
// pipeline draws it for the same matrices, materials and lights. Each scene below
// is rendered by vkphong and by OSMesa and compared away from geometry edges.
#include "gl_reference.h"
#include "gpu_environment.h"
#include "scene_text.h"

#include "image/png_file.h"
#include "scenefile/loader.h"

#include <algorithm>
#include <iostream>
#include <sstream>

namespace vkphong::test {
namespace {

constexpr uint32_t kWidth = 160, kHeight = 120;
constexpr int kTolerance = 1;  // per channel, in 1/255

int difference(glm::ivec3 a, glm::ivec3 b) {
    const glm::ivec3 d = glm::abs(a - b);
    return std::max(d.r, std::max(d.g, d.b));
}

// True when the 3x3 block around (x, y) is one colour (to within the tolerance):
// the pixel is not on a geometry edge, so rasterisation rules cannot decide it.
bool uniformAround(const Pixels& p, uint32_t x, uint32_t y) {
    if (x == 0 || y == 0 || x + 1 >= p.width || y + 1 >= p.height) return false;
    for (uint32_t j = y - 1; j <= y + 1; ++j)
        for (uint32_t i = x - 1; i <= x + 1; ++i)
            if (difference(p.at(i, j), p.at(x, y)) > kTolerance) return false;
    return true;
}

struct Comparison {
    int compared = 0;          // interior pixels: uniform in both images
    int comparedGeometry = 0;  // of those, not the background
    int mismatched = 0;        // of those, differing by more than the tolerance
    int maxDifference = 0;     // over the compared pixels
    int edgesDiffering = 0;    // edge pixels differing by more than the tolerance
    std::string firstMismatches;
};

Comparison compare(const Pixels& vk, const Pixels& gl, glm::ivec3 background) {
    Comparison c;
    std::ostringstream report;
    for (uint32_t y = 0; y < vk.height; ++y) {
        for (uint32_t x = 0; x < vk.width; ++x) {
            const glm::ivec3 a = vk.at(x, y), b = gl.at(x, y);
            const int diff = difference(a, b);
            if (!uniformAround(vk, x, y) || !uniformAround(gl, x, y)) {
                c.edgesDiffering += diff > kTolerance;
                continue;
            }
            ++c.compared;
            c.comparedGeometry += difference(a, background) > kTolerance;
            c.maxDifference = std::max(c.maxDifference, diff);
            if (diff > kTolerance && ++c.mismatched <= 5)
                report << "  (" << x << ", " << y << "): vkphong (" << a.r << ", " << a.g << ", " << a.b
                       << "), GL (" << b.r << ", " << b.g << ", " << b.b << ")\n";
        }
    }
    c.firstMismatches = report.str();
    return c;
}

class GlReference : public ValidatedTest {
protected:
    void expectMatchesFixedFunctionGl(const scene::Scene& s) {
        const Pixels vk = renderScene(s, {kWidth, kHeight, render::ShadingMode::Diffuse, 1});
        const Pixels gl{kWidth, kHeight, renderFixedFunctionGl(s, kWidth, kHeight)};
        const Comparison c = compare(vk, gl, toUnorm8(s.background));
        const int total = int(kWidth * kHeight);
        std::cout << "  compared " << c.compared << " of " << total << " pixels (" << c.comparedGeometry
                  << " on geometry), max difference " << c.maxDifference << "/255, edge pixels differing "
                  << c.edgesDiffering << "\n";
        EXPECT_EQ(c.mismatched, 0) << c.mismatched << " interior pixels differ by more than "
                                   << kTolerance << "/255, first ones:\n" << c.firstMismatches;
        EXPECT_GT(c.compared, total * 8 / 10) << "too few interior pixels to prove anything";
        EXPECT_GT(c.comparedGeometry, total / 50) << "too little geometry compared: the boxes are missing";
        EXPECT_LT(c.edgesDiffering, total / 20) << "edge rasterisation differs too much";
        if (HasFailure()) {  // both images next to the test binary, to look at
            const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
            image::writePng(name + ".vkphong.png", kWidth, kHeight, vk.rgba);
            image::writePng(name + ".gl.png", kWidth, kHeight, gl.rgba);
            std::cout << "  wrote " << name << ".vkphong.png and .gl.png\n";
        }
    }
};

scene::Scene load(const SceneText& text) { return scenefile::parseScene(text.json(), "test.json"); }

TEST_F(GlReference, connectingPrimitivesMatchFixedFunctionGl) {
    expectMatchesFixedFunctionGl(scenefile::loadScene(VKPHONG_SCENES "/connecting_primitives.json"));
}

TEST_F(GlReference, obliquelyRotatedBoxUnderTwoLightsMatchesFixedFunctionGl) {
    SceneText text;
    text.eye = "[4, 3, 3]";  // an oblique view: the lights must stay in world space
    text.lights = R"({ "type": "directional", "to_light": [1, 2, 3], "intensity": [0.6, 0.5, 0.4] },
                     { "type": "directional", "to_light": [-2, 0.5, 1], "intensity": [0.2, 0.4, 0.5] })";
    text.children = node(R"([ { "rotate": { "angle": 37, "axis": [1, 2, 0.5] } }, { "scale": [1.2, 1.2, 1.2] } ])");
    expectMatchesFixedFunctionGl(load(text));
}

TEST_F(GlReference, nonUniformlyScaledBoxMatchesFixedFunctionGl) {
    // A non-uniform scale between two rotations shears the box: the faces' normals
    // must come from the inverse transpose (GL's from the modelview, vkphong's from traverse).
    SceneText text;
    text.eye = "[3, 2, 4]";
    text.lights = R"({ "type": "directional", "to_light": [0.3, 1, 1], "intensity": [0.8, 0.6, 0.4] })";
    text.children = node(R"([ { "rotate": { "angle": 25, "axis": [0, 1, 0] } }, { "scale": [1.6, 0.6, 1] },
                              { "rotate": { "angle": 40, "axis": [1, 0, 1] } } ])");
    expectMatchesFixedFunctionGl(load(text));
}

TEST_F(GlReference, mirroredBoxMatchesFixedFunctionGl) {
    // det < 0: the winding flips, so the front face must too, and the normals still point out.
    SceneText text;
    text.eye = "[4, 1, 3]";
    text.lights = R"({ "type": "directional", "to_light": [1, 2, 1], "intensity": [0.9, 0.7, 0.5] })";
    text.children = node(R"([ { "rotate": { "angle": 30, "axis": [1, 1, 0] } }, { "scale": [-1.4, 1.4, 1.4] } ])");
    expectMatchesFixedFunctionGl(load(text));
}

TEST_F(GlReference, saturatingLightMatchesFixedFunctionGl) {
    // I goes well above 1 on the lit faces: both sides must clamp, not wrap.
    SceneText text;
    text.eye = "[2, -1, 5]";
    // Colours are capped at 1 by the format, so the excess comes from the sum.
    text.materials = R"("m": { "ke": [0.3, 0.1, 0], "ka": [0.6, 0.5, 0.2], "kd": [0.9, 0.8, 0.3] })";
    text.ambient = "[1, 0.9, 0.8]";
    text.lights = R"({ "type": "directional", "to_light": [0.5, 1, 2], "intensity": [1, 1, 1] },
                     { "type": "directional", "to_light": [-1, 0.5, 1], "intensity": [0.9, 0.8, 0.7] })";
    text.children = node(R"([ { "rotate": { "angle": -35, "axis": [1, 0.5, 0] } }, { "scale": [1.5, 1.5, 1.5] } ])");
    expectMatchesFixedFunctionGl(load(text));
}

// Issue 20's colour encoding: a scene file keeps GL's semantics, its textures sampled as
// stored, so a textured OBJ it imports matches GL_MODULATE with the same texture.
TEST_F(GlReference, aTexturedObjInALinearSceneMatchesGlModulate) {
    SceneText text;
    text.eye = "[0.5, 0.5, 2.2]";
    text.ambient = "[0, 0, 0]";  // GL modulates ka La too; vkphong only where ka follows kd
    text.lights = R"({ "type": "directional", "to_light": [0.3, 0.2, 1], "intensity": [0.9, 0.8, 0.7] })";
    text.children = R"({ "import": ")" + std::string(VKPHONG_TEST_DATA_DIR) + R"(/obj/textured.obj" })";
    scene::Scene s = load(text);
    ASSERT_EQ(s.color, scene::ColorEncoding::Linear);
    ASSERT_EQ(s.textures.size(), 1u);
    scene::Texture& checker = s.textures[0];
    checker.sampler.mag = checker.sampler.min = scene::Filter::Nearest;  // GL_NEAREST, level 0, in both
    checker.sampler.mipmaps = false;
    s.camera.center = {0.5f, 0.5f, 0.0f};
    expectMatchesFixedFunctionGl(s);
}

}  // namespace
}  // namespace vkphong::test
