// The renderer's instruments (docs/instruments.md): the ID and depth pass writes each
// pixel's nearest draw (index + 1) and its eye-space depth; the probe records the terms
// of the equation at one pixel on the GPU. Checked against the geometry and against the
// CPU evaluation of I = ke + ka La + sum kd Ld max(0, L.N).
#include "gpu_environment.h"
#include "scene_text.h"

#include "render/capture.h"
#include "render/frame.h"
#include "scene/pose.h"
#include "scenefile/loader.h"

#include <bit>
#include <cmath>

namespace vkphong::test {
namespace {

constexpr uint32_t kSize = 65;  // odd: the centre pixel's centre is on the view axis

struct Instrumented {
    Pixels color;
    std::vector<glm::uvec2> instruments;  // per pixel: index + 1, eye depth bits
    render::PreparedFrame frame;
    glm::uvec2 at(uint32_t x, uint32_t y) const { return instruments[y * color.width + x]; }
};

class InstrumentsTest : public ValidatedTest {
protected:
    Instrumented render(const scene::Scene& scene, render::ShadingMode mode = render::ShadingMode::Diffuse) {
        render::RendererConfig config;
        config.extent = {kSize, kSize};
        config.instruments = true;
        renderer_.emplace(device(), config);
        renderer_->setScene(scene);
        Instrumented out;
        out.frame = render::prepareFrame(scene, scene::filePose(scene), 1.0f, {mode});
        capture_.render(*renderer_, out.frame.draws, out.frame.uniforms);
        const std::span<const uint8_t> rgba = capture_.readback(*renderer_);
        out.color = {kSize, kSize, {rgba.begin(), rgba.end()}};
        const std::span<const glm::uvec2> instruments = capture_.readbackInstruments(*renderer_);
        out.instruments.assign(instruments.begin(), instruments.end());
        return out;
    }
    const shader::GpuProbe& probe(const Instrumented& image, uint32_t x, uint32_t y) {
        const glm::uvec2 found = image.at(x, y);
        const render::ProbeTarget target{found.x - 1, {int32_t(x), int32_t(y)}, found.y};
        return capture_.probe(*renderer_, image.frame.draws, image.frame.uniforms, target);
    }

    std::optional<render::Renderer> renderer_;
    render::Capture capture_{device()};
};

scene::Scene load(const SceneText& text) { return scenefile::parseScene(text.json(), "test.json"); }

// A 2x2x2 box centred at (0, 0, z): seen from (0, 0, 5) its front face is at depth 4 - z.
std::string boxAt(float z, const std::string& material = "m") {
    return node(R"([ { "translate": [0, 0, )" + std::to_string(z) + R"(] }, { "scale": [2, 2, 2] } ])", "box",
                material);
}

TEST_F(InstrumentsTest, theCentrePixelHoldsTheFaceOnBoxAndItsEyeDepth) {
    SceneText text;
    text.children = boxAt(0.0f);
    const Instrumented image = render(load(text));
    EXPECT_EQ(image.at(kSize / 2, kSize / 2).x, 1u);  // draw 0
    EXPECT_NEAR(std::bit_cast<float>(image.at(kSize / 2, kSize / 2).y), 4.0f, 1e-5f);
    EXPECT_EQ(image.at(0, 0).x, 0u);  // background
    EXPECT_EQ(std::bit_cast<float>(image.at(0, 0).y), std::numeric_limits<float>::infinity());
}

TEST_F(InstrumentsTest, whereTwoBoxesOverlapTheNearOneIsFoundWhicheverIsDrawnFirst) {
    for (const bool nearFirst : {true, false}) {
        SceneText text;
        const std::string nearBox = boxAt(1.0f), farBox = boxAt(-1.0f);
        text.children = nearFirst ? nearBox + ", " + farBox : farBox + ", " + nearBox;
        const Instrumented image = render(load(text));
        const glm::uvec2 centre = image.at(kSize / 2, kSize / 2);
        EXPECT_EQ(centre.x, nearFirst ? 1u : 2u) << "near box drawn first: " << nearFirst;
        EXPECT_NEAR(std::bit_cast<float>(centre.y), 3.0f, 1e-5f);
    }
}

TEST_F(InstrumentsTest, theIdCoverageIsExactlyThePixelsTheColourPassDrew) {
    SceneText text;
    text.children = node(R"([ { "rotate": { "angle": 30, "axis": [1, 1, 0] } }, { "scale": [2, 2, 2] } ])");
    const Instrumented image = render(load(text));
    const glm::ivec3 background = image.color.at(0, 0);
    int covered = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const bool drawn = image.color.at(x, y) != background;
            covered += drawn;
            EXPECT_EQ(image.at(x, y).x, drawn ? 1u : 0u) << "pixel " << x << "," << y;
        }
    EXPECT_GT(covered, 500);
}

TEST_F(InstrumentsTest, instrumentsLeaveTheColourImageAsWithout) {
    SceneText text;
    text.children = boxAt(1.0f) + ", " + boxAt(-1.0f);
    const scene::Scene scene = load(text);
    EXPECT_EQ(render(scene).color.rgba, renderScene(scene, {.width = kSize, .height = kSize}).rgba);
}

TEST_F(InstrumentsTest, probeOfAFaceOnBoxGivesEachTermOfTheEquation) {
    SceneText text;
    text.children = boxAt(0.0f);
    const scene::Scene scene = load(text);
    const Instrumented image = render(scene);
    const shader::GpuProbe& p = probe(image, kSize / 2, kSize / 2);
    ASSERT_EQ(p.target.z, 1u) << "no fragment matched";
    const scene::Material& m = scene.materials[0];
    const glm::vec3 N{0, 0, 1}, L = scene.lights[0].toLight, Ld = scene.lights[0].intensity;
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(p.ke[c], m.ke[c], 1e-6f);
        EXPECT_NEAR(p.ambient[c], m.ka[c] * scene.ambient[c], 1e-6f);
        EXPECT_NEAR(p.diffuse[0][c], m.kd[c] * Ld[c] * std::max(0.0f, glm::dot(L, N)), 1e-6f);
        EXPECT_EQ(p.specular[0][c], 0.0f);  // the diffuse mode has none
        EXPECT_NEAR(p.normal[c], N[c], 1e-6f);
    }
    EXPECT_NEAR(p.position.z, 1.0f, 1e-5f);
    EXPECT_TRUE(near(image.color.center(), toUnorm8(glm::vec3(p.sum)), 0));
}

TEST_F(InstrumentsTest, probeSumClampedIsTheCapturedPixelAtEveryCoveredPixel) {
    SceneText text;
    text.children = node(R"([ { "rotate": { "angle": 30, "axis": [1, 1, 0] } }, { "scale": [2, 2, 2] } ])");
    const Instrumented image = render(load(text), render::ShadingMode::Blinn);
    int probed = 0;
    for (uint32_t y = 0; y < kSize; y += 4)
        for (uint32_t x = 0; x < kSize; x += 4) {
            if (image.at(x, y).x == 0) continue;
            const shader::GpuProbe& p = probe(image, x, y);
            ASSERT_EQ(p.target.z, 1u) << "pixel " << x << "," << y;
            EXPECT_TRUE(near(image.color.at(x, y), toUnorm8(glm::vec3(p.sum)), 0)) << "pixel " << x << "," << y;
            ++probed;
        }
    EXPECT_GT(probed, 20);
}

}  // namespace
}  // namespace vkphong::test
