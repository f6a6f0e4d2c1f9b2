// Orthographic cameras on lavapipe: a box covers side / height of the rows (and side /
// (height aspect) of the columns), the same pixels from any eye distance, and a face-on
// surface is lit as in perspective and as the equation says.
#include "gpu_environment.h"
#include "phong_reference.h"
#include "scene_text.h"

#include "scenefile/loader.h"

namespace vkphong::test {
namespace {

class OrthographicProbe : public ValidatedTest {};

// The scene text's camera (eye `text.eye`, looking at the origin) made orthographic,
// `height` high, with a far plane beyond any eye used here.
scene::Scene orthographic(const SceneText& text, const std::string& height) {
    std::string json = text.json();
    const std::string perspective = R"("fovy": 30, "near": 0.1, "far": 100)";
    json.replace(json.find(perspective), perspective.size(),
                 R"("projection": "orthographic", "height": )" + height + R"(, "near": 0.1, "far": 500)");
    return scenefile::parseScene(json, "test.json");
}

// The pixels whose colour is not the background's: their count and bounding box.
struct Covered {
    long pixels = 0;
    uint32_t minX = ~0u, minY = ~0u, maxX = 0, maxY = 0;
};

Covered covered(const Pixels& image, glm::ivec3 background) {
    Covered c;
    for (uint32_t y = 0; y < image.height; ++y) {
        for (uint32_t x = 0; x < image.width; ++x) {
            if (image.at(x, y) == background) continue;
            ++c.pixels;
            c.minX = std::min(c.minX, x), c.maxX = std::max(c.maxX, x);
            c.minY = std::min(c.minY, y), c.maxY = std::max(c.maxY, y);
        }
    }
    return c;
}

SceneText boxOfSideTwo(const std::string& eye) {
    SceneText text;
    text.eye = eye;
    text.children = node(R"([ { "scale": [2, 2, 2] } ])");
    return text;
}

// Height 4 over 64 rows: 16 pixels a unit, so the 2-unit front face is 32 x 32 pixels,
// centred; at 96 x 48 (aspect 2, the view 8 units wide) 12 pixels a unit both ways.
TEST_F(OrthographicProbe, aBoxCoversItsSideOverTheHeightOfTheImage) {
    const SceneText text = boxOfSideTwo("[0, 0, 5]");
    const scene::Scene s = orthographic(text, "4");
    const glm::ivec3 background = toUnorm8(s.background);
    const Covered square = covered(renderScene(s), background);
    EXPECT_EQ(square.pixels, 32 * 32);
    EXPECT_EQ(square.minX, 16u);
    EXPECT_EQ(square.maxX, 47u);
    EXPECT_EQ(square.minY, 16u);
    EXPECT_EQ(square.maxY, 47u);
    const Covered wide = covered(renderScene(s, {.width = 96, .height = 48}), background);
    EXPECT_EQ(wide.pixels, 24 * 24);
    EXPECT_EQ(wide.minX, 36u);
    EXPECT_EQ(wide.maxX, 59u);
    EXPECT_EQ(wide.minY, 12u);
    EXPECT_EQ(wide.maxY, 35u);
}

// The defining property: moving the eye along the view axis changes nothing on screen
// (in perspective, the nearer eye shows the box larger).
TEST_F(OrthographicProbe, theImageIsTheSameAtTwoEyeDistances) {
    const Pixels nearer = renderScene(orthographic(boxOfSideTwo("[0, 0, 5]"), "4"));
    const Pixels farther = renderScene(orthographic(boxOfSideTwo("[0, 0, 200]"), "4"));
    EXPECT_EQ(nearer.rgba, farther.rgba);
    // Off axis too: the eye moved along (1, 2, 3) from the centre.
    EXPECT_EQ(renderScene(orthographic(boxOfSideTwo("[1, 2, 3]"), "4")).rgba,
              renderScene(orthographic(boxOfSideTwo("[10, 20, 30]"), "4")).rgba);
}

// A face-on plane (the plane mesh turned to face +z) under an oblique light: diffuse
// shading does not involve the eye, so it is the perspective value, the equation's.
TEST_F(OrthographicProbe, aFaceOnPlaneIsLitAsInPerspective) {
    SceneText text;
    text.lights = R"({ "type": "directional", "to_light": [0.3, 0.4, 1], "intensity": [0.8, 0.6, 0.4] })";
    text.children = node(R"([ { "rotate": { "angle": 90, "axis": [1, 0, 0] } }, { "scale": [3, 1, 3] } ])", "plane");
    const scene::Scene ortho = orthographic(text, "2");
    const scene::Scene persp = scenefile::parseScene(text.json(), "test.json");
    const glm::ivec3 expected = toUnorm8(phongDiffuse(ortho.materials[0], ortho, {0, 0, 1}));
    EXPECT_TRUE(near(renderScene(ortho).center(), expected));
    EXPECT_TRUE(near(renderScene(persp).center(), expected));
    EXPECT_TRUE(near(renderScene(ortho).at(5, 60), renderScene(persp).at(5, 60), 0));  // off centre as well
}

// Specular in an orthographic view: V is the view axis at every point (frame.eye is
// (0, 0, 1, 0) here), so a face-on surface lit along the axis has the whole highlight in
// every pixel, not only where the eye is straight above it. Enabled once the shaders
// compute V as normalize(frame.eye.xyz - frame.eye.w * P) (shaders/shared.h).
TEST_F(OrthographicProbe, theHighlightUsesTheViewAxisAtEveryPoint) {
    SceneText text;
    text.materials = R"("m": { "kd": [0.2, 0.2, 0.2], "ks": [0.6, 0.6, 0.6], "shininess": 50 })";
    text.ambient = "[0, 0, 0]";
    text.lights = R"({ "type": "directional", "to_light": [0, 0, 1], "intensity": [1, 1, 1] })";
    text.children = node(R"([ { "scale": [40, 40, 1] } ])");
    const scene::Scene s = orthographic(text, "4");
    const glm::ivec3 expected =
        toUnorm8(illuminate(s.materials[0], s, {0, 0, 1}, {0, 0, 1}, render::ShadingMode::Phong));
    const Pixels image = renderScene(s, {.mode = render::ShadingMode::Phong});
    EXPECT_TRUE(near(image.center(), expected));
    EXPECT_TRUE(near(image.at(1, 1), expected));  // a corner, 2.8 units off the axis
}

}  // namespace
}  // namespace vkphong::test
