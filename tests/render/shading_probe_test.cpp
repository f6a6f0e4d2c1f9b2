// Probes of the lecture's iterations: each pixel is checked against
// I = ke + ka La + sum kd Ld max(0, L.N) computed on the CPU, within 1/255.
#include "gpu_environment.h"
#include "scene_text.h"

#include "scenefile/loader.h"

#include <cmath>

namespace vkphong::test {
namespace {

using render::ShadingMode;

class ShadingProbe : public ValidatedTest {};

const glm::vec3 kFaceOn{0, 0, 1};  // the box's +z face, looking at the camera

scene::Scene load(const SceneText& text) { return scenefile::parseScene(text.json(), "test.json"); }

TEST_F(ShadingProbe, faceOnBoxInEachShadingModeAddsOneTerm) {
    SceneText text;
    text.children = node(R"([ { "scale": [2, 2, 2] } ])");
    const scene::Scene s = load(text);
    const scene::Material& m = s.materials[0];
    const glm::vec3 ke = m.ke, keKa = m.ke + m.ka * s.ambient;
    EXPECT_TRUE(near(renderScene(s, {.mode = ShadingMode::Emissive}).center(), toUnorm8(ke)));
    EXPECT_TRUE(near(renderScene(s, {.mode = ShadingMode::Ambient}).center(), toUnorm8(keKa)));
    EXPECT_TRUE(near(renderScene(s, {.mode = ShadingMode::Diffuse}).center(), toUnorm8(phongDiffuse(m, s, kFaceOn))));
    // The diffuse term here is kd Ld (N.L = 1): check one channel by hand too.
    EXPECT_EQ(toUnorm8(phongDiffuse(m, s, kFaceOn)).r, std::lround((0.05f + 0.2f * 0.25f + 0.5f * 0.8f) * 255.0f));
}

TEST_F(ShadingProbe, rotatedBoxFaceGetsCosineOfAngle) {
    SceneText text;
    text.children = node(R"([ { "rotate": { "angle": 30, "axis": [0, 1, 0] } }, { "scale": [2, 2, 2] } ])");
    const scene::Scene s = load(text);
    const glm::vec3 N{std::sin(glm::radians(30.0f)), 0, std::cos(glm::radians(30.0f))};
    ASSERT_NEAR(glm::dot(N, s.lights[0].toLight), std::sqrt(3.0f) / 2.0f, 1e-6f);
    EXPECT_TRUE(near(renderJson(text.json()).center(), toUnorm8(phongDiffuse(s.materials[0], s, N))));
}

TEST_F(ShadingProbe, lightFromBehindGivesAmbientOnly) {
    SceneText text;
    text.lights = R"({ "type": "directional", "to_light": [0, 0, -1], "intensity": [1, 1, 1] })";
    text.children = node(R"([ { "scale": [2, 2, 2] } ])");
    const scene::Scene s = load(text);
    const scene::Material& m = s.materials[0];
    EXPECT_TRUE(near(renderJson(text.json()).center(), toUnorm8(m.ke + m.ka * s.ambient)));
}

TEST_F(ShadingProbe, twoLightsAdd) {
    SceneText text;
    text.lights = R"({ "type": "directional", "to_light": [0, 0, 1], "intensity": [0.3, 0.2, 0.1] },
                     { "type": "directional", "to_light": [1, 0, 1], "intensity": [0.4, 0.5, 0.6] })";
    text.children = node(R"([ { "scale": [2, 2, 2] } ])");
    const scene::Scene s = load(text);
    const scene::Material& m = s.materials[0];
    const glm::vec3 expected = m.ke + m.ka * s.ambient + m.kd * glm::vec3(0.3f, 0.2f, 0.1f) +
                               m.kd * glm::vec3(0.4f, 0.5f, 0.6f) * (1.0f / std::sqrt(2.0f));
    EXPECT_TRUE(near(renderJson(text.json()).center(), toUnorm8(expected)));
}

TEST_F(ShadingProbe, saturationClampsEachChannelAtOne) {
    SceneText text;
    text.materials = R"("m": { "ke": [0.6, 0, 0], "ka": [0, 0, 0], "kd": [1, 1, 0.2] })";
    text.lights = R"({ "type": "directional", "to_light": [0, 0, 1], "intensity": [1, 1, 1] })";
    text.children = node(R"([ { "scale": [2, 2, 2] } ])");
    // r = 0.6 + 1 clamps to 1; g = 1 exactly; b = 0.2 stays.
    EXPECT_TRUE(near(renderJson(text.json()).center(), {255, 255, 51}));
}

TEST_F(ShadingProbe, emptyPixelsShowTheBackground) {
    SceneText text;
    text.children = node(R"([ { "scale": [0.5, 0.5, 0.5] } ])");
    const Pixels p = renderJson(text.json());
    EXPECT_TRUE(near(p.at(0, 0), toUnorm8({0.11f, 0.2f, 0.42f}), 0));
    EXPECT_TRUE(near(p.at(p.width - 1, p.height - 1), toUnorm8({0.11f, 0.2f, 0.42f}), 0));
}

}  // namespace
}  // namespace vkphong::test
