// Probes of geometry: normals under non-uniform and mirroring scales, depth,
// image orientation, multisampling.
#include "gpu_environment.h"
#include "scene_text.h"

#include "scenefile/loader.h"

#include <cmath>

namespace vkphong::test {
namespace {

class GeometryProbe : public ValidatedTest {};

scene::Scene load(const SceneText& text) { return scenefile::parseScene(text.json(), "test.json"); }

TEST_F(GeometryProbe, nonUniformScaleKeepsNormalsPerpendicular) {
    // M = S(1,3,1) Rx(30): the box's +z face tilts down. Its true normal comes from
    // the transformed face itself (cross product of its transformed edges); M n,
    // the wrong normal, would face away from this light and leave ambient only.
    SceneText text;
    text.lights = R"({ "type": "directional", "to_light": [0, 1, 1], "intensity": [0.8, 0.6, 0.4] })";
    text.eye = "[0, 0, 8]";
    text.children = node(R"([ { "scale": [1, 3, 1] }, { "rotate": { "angle": 30, "axis": [1, 0, 0] } } ])");
    const scene::Scene s = load(text);
    const float c = std::cos(glm::radians(30.0f)), sn = std::sin(glm::radians(30.0f));
    const glm::vec3 edgeX{1, 0, 0}, edgeY{0, 3 * c, sn};  // S Rx(30) applied to the face's x and y edges
    const glm::vec3 N = glm::normalize(glm::cross(edgeX, edgeY));
    const glm::vec3 wrong = glm::normalize(glm::vec3(0, -3 * sn, c));
    ASSERT_LT(glm::dot(wrong, s.lights[0].toLight), 0.0f);
    ASSERT_GT(glm::dot(N, s.lights[0].toLight), 0.5f);
    EXPECT_TRUE(near(renderScene(s).center(), toUnorm8(phongDiffuse(s.materials[0], s, N))));
}

TEST_F(GeometryProbe, mirroredBoxShowsItsLitOutsideFace) {
    // scale(-1,1,1) flips the winding; if the front face were not flipped the
    // outside would be culled and the inside of the far face (N = -z) would show.
    SceneText text;
    text.children = node(R"([ { "scale": [-2, 2, 2] } ])");
    const scene::Scene s = load(text);
    EXPECT_TRUE(near(renderScene(s).center(), toUnorm8(phongDiffuse(s.materials[0], s, {0, 0, 1}))));
}

TEST_F(GeometryProbe, mirroredSideFaceIsLitFromItsOwnSide) {
    // After scale(-1,1,1), the face that was -x sits at +x with outward normal +x.
    SceneText text;
    text.lights = R"({ "type": "directional", "to_light": [1, 0, 0], "intensity": [1, 1, 1] })";
    text.eye = "[6, 0, 0]";
    text.children = node(R"([ { "scale": [-2, 2, 2] } ])");
    const scene::Scene s = load(text);
    EXPECT_TRUE(near(renderScene(s).center(), toUnorm8(phongDiffuse(s.materials[0], s, {1, 0, 0}))));
}

TEST_F(GeometryProbe, nearBoxHidesFarOneWhateverTheDrawOrder) {
    SceneText text;
    text.materials = R"("near": { "ke": [1, 0, 0] }, "far": { "ke": [0, 1, 0] })";
    const std::string nearBox = node(R"([ { "translate": [0, 0, 1] } ])", "box", "near");
    const std::string farBox = node(R"([ { "translate": [0, 0, -1] }, { "scale": [3, 3, 1] } ])", "box", "far");
    for (const std::string& children : {nearBox + "," + farBox, farBox + "," + nearBox}) {
        text.children = children;
        const Pixels p = renderJson(text.json(), {.mode = render::ShadingMode::Emissive});
        EXPECT_TRUE(near(p.center(), {255, 0, 0}, 0));
        EXPECT_TRUE(near(p.at(p.width / 2, p.height / 8 + 2), {0, 255, 0}, 0));  // only the far box there
    }
}

TEST_F(GeometryProbe, plusXIsRightAndPlusYIsUpInTheImage) {
    SceneText text;
    text.materials = R"("x": { "ke": [1, 0, 0] }, "y": { "ke": [0, 1, 0] })";
    text.children = node(R"([ { "translate": [1, 0, 0] }, { "scale": [0.5, 0.5, 0.5] } ])", "box", "x") + "," +
                    node(R"([ { "translate": [0, 1, 0] }, { "scale": [0.5, 0.5, 0.5] } ])", "box", "y");
    const Pixels p = renderJson(text.json(), {.width = 64, .height = 64, .mode = render::ShadingMode::Emissive});
    // At distance 5 with fovy 30, one unit is 64 / (2 * 5 tan 15deg) = 23.9 pixels.
    EXPECT_TRUE(near(p.at(32 + 24, 32), {255, 0, 0}, 0));   // right of centre
    EXPECT_TRUE(near(p.at(32, 32 - 24), {0, 255, 0}, 0));   // above centre: a smaller row
    EXPECT_TRUE(near(p.at(32 - 24, 32), toUnorm8({0.11f, 0.2f, 0.42f})));
    EXPECT_TRUE(near(p.at(32, 32 + 24), toUnorm8({0.11f, 0.2f, 0.42f})));
}

TEST_F(GeometryProbe, planeIsVisibleFromBelowAndAbove) {
    SceneText text;
    text.materials = R"("m": { "ke": [0, 0, 1] })";
    text.children = node(R"([ { "scale": [4, 1, 4] } ])", "plane");
    for (const char* eye : {"[0, 5, 0.01]", "[0, -5, 0.01]"}) {
        text.eye = eye;
        EXPECT_TRUE(near(renderJson(text.json(), {.mode = render::ShadingMode::Emissive}).center(), {0, 0, 255}, 0))
            << "eye " << eye;
    }
}

TEST_F(GeometryProbe, multisamplingBlendsEdgesAndKeepsInteriors) {
    SceneText text;
    text.materials = R"("m": { "ke": [1, 1, 1] })";
    text.background = "[0, 0, 0]";
    text.children = node(R"([ { "rotate": { "angle": 20, "axis": [0, 0, 1] } }, { "scale": [2, 2, 2] } ])");
    const Pixels one = renderJson(text.json(), {.mode = render::ShadingMode::Emissive, .samples = 1});
    const Pixels four = renderJson(text.json(), {.mode = render::ShadingMode::Emissive, .samples = 4});
    EXPECT_TRUE(near(four.center(), {255, 255, 255}, 0));
    int partial = 0, binary = 0;
    for (uint32_t y = 0; y < four.height; ++y)
        for (uint32_t x = 0; x < four.width; ++x) {
            const int v4 = four.at(x, y).r, v1 = one.at(x, y).r;
            partial += v4 > 0 && v4 < 255;
            binary += v1 > 0 && v1 < 255;
        }
    EXPECT_EQ(binary, 0);      // one sample: every pixel is in or out
    EXPECT_GT(partial, 40);    // four samples: the slanted edges are blended
}

}  // namespace
}  // namespace vkphong::test
