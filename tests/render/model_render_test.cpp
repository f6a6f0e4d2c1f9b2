// Imported models as drawn: an OBJ's concave polygon covers exactly its own area, and a
// two-sided surface is lit on the side the eye sees.
#include "gpu_environment.h"

#include "scenefile/model_scene.h"

#include <cmath>

namespace vkphong::test {
namespace {

std::filesystem::path data(const std::string& name) { return std::filesystem::path(VKPHONG_TEST_DATA_DIR) / name; }

// Pixels that are not the background (black in a model's scene).
std::size_t coveredPixels(const Pixels& p) {
    std::size_t n = 0;
    for (uint32_t y = 0; y < p.height; ++y)
        for (uint32_t x = 0; x < p.width; ++x) n += p.at(x, y) != glm::ivec3(0) ? 1 : 0;
    return n;
}

// concave_u.obj seen face-on from distance d along its normal n = (0, -0.8, 0.6), with
// a light from the eye's side so every covered pixel is lit.
scene::Scene faceOnU(float d) {
    scene::Scene s = scenefile::sceneForModel(data("obj/concave_u.obj"));
    const glm::vec3 centre{1.5f, 0.6f, 0.8f}, n{0.0f, -0.8f, 0.6f};  // the outline's (1.5, 1)
    s.camera = scene::Camera{};
    s.camera.eye = centre + d * n;
    s.camera.center = centre;
    s.camera.up = {0.0f, 0.6f, 0.8f};  // the outline's b axis
    s.camera.fovy = 45.0f;
    s.camera.near = 1.0f;
    s.camera.far = 10.0f;
    s.lights = {{scene::Light::Type::Directional, n, glm::vec3(1.0f)}};
    return s;
}

class ModelRender : public ValidatedTest {};

TEST_F(ModelRender, aConcavePolygonCoversItsOwnAreaWithinItsEdgePixels) {
    constexpr float d = 5.0f;
    constexpr uint32_t side = 256;
    const Pixels p = renderScene(faceOnU(d), {.width = side, .height = side});
    // Face-on at distance d: one unit spans (side / 2) / (d tan(fovy / 2)) pixels.
    const double perUnit = side / 2.0 / (d * std::tan(glm::radians(22.5)));
    const double area = 5.0 * perUnit * perUnit;  // 3x2 less the 1x1 notch
    const double edge = 12.0 * perUnit * 0.5;     // half a pixel along the 12-unit outline
    const auto covered = double(coveredPixels(p));
    EXPECT_NEAR(covered, area, edge) << "a fan across the notch would cover " << 6.0 * perUnit * perUnit;
    // The notch itself, at the outline's (1.5, 1.5) (1/4 above the centre), is empty.
    EXPECT_EQ(p.at(side / 2, side / 2 - uint32_t(0.5 * perUnit)), glm::ivec3(0));
}

TEST_F(ModelRender, aTwoSidedSurfaceIsLitOnTheSideTheEyeSees) {
    // The same polygon from behind (eye along -n) with the light behind too: N turns
    // towards the eye, so N.L = 1 there as from the front.
    scene::Scene front = faceOnU(5.0f), back = faceOnU(-5.0f);
    back.lights[0].toLight = -back.lights[0].toLight;
    front.ambient = back.ambient = glm::vec3(0.0f);
    const glm::ivec3 lit = toUnorm8(glm::vec3(0.8f));  // the default material's kd, N.L = 1
    const RenderRequest linear{.color = scene::ColorEncoding::Linear};  // I as computed
    const Pixels a = renderScene(front, linear), b = renderScene(back, linear);
    EXPECT_TRUE(near(a.at(32, 40), lit));  // the outline's (1.5, 0.5)
    EXPECT_TRUE(near(b.at(32, 40), lit));
}

}  // namespace
}  // namespace vkphong::test
