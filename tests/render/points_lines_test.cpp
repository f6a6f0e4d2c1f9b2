// Points and lines (scene::Mesh::primitive; issue 20 problem 6, the renderer's side):
// drawn one pixel wide with the unlit rule I = ke + ka La + kd (docs/shaders.md, "Points
// and lines"), whatever the lights, in every interpolation, each mode showing its terms.
#include "gpu_environment.h"

#include "scene/camera_fit.h"

namespace vkphong::test {
namespace {

constexpr uint32_t kSide = 64;
constexpr uint32_t kLineRow = 20;
constexpr glm::uvec2 kPoint{40, 45};

// The centre of pixel (x, y) in the orthographic view of [-1, 1] x [-1, 1] below.
glm::vec3 pixelCentre(uint32_t x, uint32_t y) {
    return {-1.0f + (float(x) + 0.5f) * 2.0f / kSide, 1.0f - (float(y) + 0.5f) * 2.0f / kSide, 0.0f};
}

scene::Mesh lineAcross() {
    scene::Mesh m;
    m.primitive = scene::Primitive::Lines;
    m.vertices = {{pixelCentre(0, kLineRow) - glm::vec3(0.5f, 0, 0), glm::vec3(0.0f)},
                  {pixelCentre(kSide - 1, kLineRow) + glm::vec3(0.5f, 0, 0), glm::vec3(0.0f)}};
    m.indices = {0, 1};
    return m;
}

scene::Mesh onePoint() {
    scene::Mesh m;
    m.primitive = scene::Primitive::Points;
    m.vertices = {{pixelCentre(kPoint.x, kPoint.y), glm::vec3(0.0f)}};  // no normal
    m.indices = {0};
    return m;
}

scene::Material material() {
    scene::Material m;
    m.ke = {0.1f, 0.05f, 0.0f};
    m.ka = {0.2f, 0.4f, 0.3f};
    m.kd = {0.5f, 0.2f, 0.1f};
    m.ks = glm::vec3(1.0f);  // no specular term: it would show in phong and blinn
    return m;
}

// A line across row kLineRow and a point at kPoint, lit by a dim light from the side (its
// N.L would be anything but 1) and La 0.5, on a blue background.
scene::Scene pointsAndLines() {
    scene::Scene s;
    s.meshes = {lineAcross(), onePoint()};
    s.materials = {material()};
    s.root.geometry = {scene::Geometry{0, 0, {}}, scene::Geometry{1, 0, {}}};
    s.lights = {{scene::Light::Type::Directional, glm::normalize(glm::vec3(1, 1, 0.2f)), glm::vec3(0.3f)}};
    s.ambient = glm::vec3(0.5f);
    s.background = {0.11f, 0.2f, 0.42f};
    s.camera.projection = scene::Camera::Projection::Orthographic;
    s.camera.height = 2.0f;
    s.camera.eye = {0.0f, 0.0f, 1.0f};
    s.camera.near = 0.5f;
    s.camera.far = 2.0f;
    return s;
}

glm::vec3 expected(render::ShadingMode mode) {
    const scene::Material m = material();
    glm::vec3 I = m.ke;
    if (mode >= render::ShadingMode::Ambient) I += m.ka * 0.5f;
    if (mode >= render::ShadingMode::Diffuse) I += m.kd;
    return I;
}

class PointsAndLines : public ValidatedTest {};

TEST_F(PointsAndLines, areDrawnOnePixelWideWithTheUnlitRuleInEveryModeAndInterpolation) {
    const scene::Scene s = pointsAndLines();
    const glm::ivec3 background = toUnorm8(s.background);
    using render::Interpolation, render::ShadingMode;
    for (const Interpolation interpolation : {Interpolation::Phong, Interpolation::Gouraud, Interpolation::Flat}) {
        for (const ShadingMode mode : {ShadingMode::Emissive, ShadingMode::Ambient, ShadingMode::Diffuse,
                                       ShadingMode::Blinn}) {
            const Pixels p = renderScene(s, {.width = kSide, .height = kSide, .mode = mode,
                                             .interpolation = interpolation});
            const glm::ivec3 lit = toUnorm8(expected(mode));
            const std::string what = std::string(render::interpolationName(interpolation)) + ", " +
                                     render::shadingModeName(mode);
            for (uint32_t x = 1; x + 1 < kSide; ++x) {
                EXPECT_TRUE(near(p.at(x, kLineRow), lit)) << what << ": line at x " << x;
                EXPECT_TRUE(near(p.at(x, kLineRow - 1), background)) << what << ": above the line at x " << x;
                EXPECT_TRUE(near(p.at(x, kLineRow + 1), background)) << what << ": below the line at x " << x;
            }
            EXPECT_TRUE(near(p.at(kPoint.x, kPoint.y), lit)) << what << ": the point";
            for (const glm::ivec2 d : {glm::ivec2(1, 0), glm::ivec2(-1, 0), glm::ivec2(0, 1), glm::ivec2(0, -1)})
                EXPECT_TRUE(near(p.at(kPoint.x + d.x, kPoint.y + d.y), background)) << what << ": beside the point";
        }
    }
}

TEST_F(PointsAndLines, aSplitFrameDrawsThemAsTheWholeOne) {
    // Parts count primitives: one line, one point, a part each.
    const scene::Scene s = pointsAndLines();
    const Pixels whole = renderScene(s, {.width = kSide, .height = kSide});
    const Pixels split = renderScene(s, {.width = kSide, .height = kSide, .trianglesPerPart = 1});
    EXPECT_EQ(whole.rgba, split.rgba);
}

TEST(PointsAndLinesFit, theCameraFitCountsThem) {
    const scene::Scene s = pointsAndLines();
    const std::optional<scene::BoundingSphere> bounds = scene::drawnBounds(s, {});
    ASSERT_TRUE(bounds);
    EXPECT_GE(bounds->radius, 1.0f);  // half the line's length at least
}

}  // namespace
}  // namespace vkphong::test
