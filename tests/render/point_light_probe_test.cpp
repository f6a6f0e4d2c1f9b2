// Point lights against the closed form (GL 2.1, section 2.14.1), within 1/255. The
// camera looks straight down at a big face-on plane (N = +y) from (0, 6, 0); with an
// odd image size the centre pixel sees the origin, so moving the light moves d and
// cos(theta) there by known amounts:
//     I = ke + ka La + att(d) kd Ld max(0, N.L) (+ att(d) ks Ld spec),  att = 1 / (k0 + k1 d + k2 d^2)
// Rows of pixels are checked at the world point each pixel sees (light_reference.h).
#include "gpu_environment.h"
#include "light_reference.h"
#include "scene_text.h"

#include "scenefile/loader.h"

#include <cmath>

namespace vkphong::test {
namespace {

using render::Interpolation;
using render::ShadingMode;

constexpr uint32_t kSize = 65;

Pixels render(const SceneText& text, ShadingMode mode = ShadingMode::Diffuse,
              Interpolation interpolation = Interpolation::Phong) {
    return renderJson(text.json(), {.width = kSize, .height = kSize, .mode = mode, .interpolation = interpolation});
}

// The ground under `lights` with material m given as a JSON object.
SceneText shinyGround(const std::string& lights, const std::string& material) {
    SceneText text = groundUnder(lights);
    text.materials = R"("m": )" + material;
    return text;
}

class PointLightProbe : public ValidatedTest {};

TEST_F(PointLightProbe, atTheFootOfTheLightItIsKdLdOverTheAttenuation) {
    // h = 2, k = (1, 0.5, 0.25): 1 + 1 + 1 = 3. h = 3, k = (0.5, 0.2, 0.1): 0.5 + 0.6 + 0.9 = 2.
    struct Case { float h; glm::vec3 k; float denominator; };
    for (const Case& c : {Case{2, {1, 0.5f, 0.25f}, 3}, Case{3, {0.5f, 0.2f, 0.1f}, 2}}) {
        const SceneText text = groundUnder(pointLight({0, c.h, 0}, c.k));
        const scene::Scene s = parseText(text);
        const scene::Material& m = s.materials[0];
        const glm::vec3 expected = m.ke + m.ka * s.ambient + m.kd * s.lights[0].intensity / c.denominator;
        EXPECT_TRUE(near(render(text).center(), toUnorm8(expected))) << "h = " << c.h;
    }
}

TEST_F(PointLightProbe, atAnOffsetItIsTheCosineTimesTheFalloff) {
    // The light moved by x: d = sqrt(h^2 + x^2), cos(theta) = h / d. (1.5, 2): d = 2.5, cos 0.8.
    const glm::vec3 k{0.4f, 0.3f, 0.2f};
    for (const glm::vec2 xh : {glm::vec2(1.5f, 2.0f), glm::vec2(-3.0f, 1.0f), glm::vec2(0.5f, 4.0f)}) {
        const SceneText text = groundUnder(pointLight({xh.x, xh.y, 0}, k));
        const scene::Scene s = parseText(text);
        const scene::Material& m = s.materials[0];
        const float d = std::hypot(xh.x, xh.y), cosTheta = xh.y / d;
        const glm::vec3 expected = m.ke + m.ka * s.ambient + m.kd * s.lights[0].intensity * cosTheta / (k.x + k.y * d + k.z * d * d);
        EXPECT_TRUE(near(render(text).center(), toUnorm8(expected))) << "x = " << xh.x << ", h = " << xh.y;
    }
}

TEST_F(PointLightProbe, everyPixelOfARowSeesTheFalloffAtItsOwnPoint) {
    // Each pixel's world point P from the camera's matrices: d and cos from P, not the
    // centre's. The light is off the row's line so both vary along it.
    const SceneText text = groundUnder(pointLight({0.3f, 1.5f, -0.4f}, {1, 0.2f, 0.3f}, "[1.5, 1.2, 0.9]"));
    const scene::Scene s = parseText(text);
    const Pixels p = render(text);
    for (uint32_t x = 0; x < kSize; x += 4) {
        const glm::vec3 P = seenOnPlane(s, kSize, kSize, x, kSize / 2);
        EXPECT_TRUE(near(p.at(x, kSize / 2), toUnorm8(diffuseOnGround(s, P)))) << "pixel " << x << " at x = " << P.x;
    }
}

TEST_F(PointLightProbe, intensitiesAboveOneAreAttenuatedFirstAndClampedOnlyAtTheEnd) {
    // Ld = 3 at d = 2 with k = (0, 0, 1): att = 1/4, so kd Ld att = 0.75 kd, not 0.25 kd
    // as a clamp of Ld to 1 would give. La above 1 scales ka the same way.
    SceneText text = groundUnder(pointLight({0, 2, 0}, {0, 0, 1}, "[3, 3, 3]"));
    text.ambient = "[2, 2, 2]";
    text.materials = R"("m": { "ke": [0, 0, 0], "ka": [0.1, 0.05, 0.02], "kd": [0.5, 0.4, 0.3] })";
    EXPECT_TRUE(near(render(text).center(), toUnorm8(glm::vec3(0.2f + 0.375f, 0.1f + 0.3f, 0.04f + 0.225f))));
    // Ld = 8 in red: 0.5 * 8 / 4 = 1, and with ka La the sum passes 1 and clamps to 255.
    text = groundUnder(pointLight({0, 2, 0}, {0, 0, 1}, "[8, 1, 0]"));
    text.ambient = "[2, 2, 2]";
    text.materials = R"("m": { "ke": [0, 0, 0], "ka": [0.1, 0.05, 0.02], "kd": [0.5, 0.4, 0.3] })";
    EXPECT_TRUE(near(render(text).center(), toUnorm8(glm::vec3(1.0f, 0.1f + 0.1f, 0.04f))));
}

TEST_F(PointLightProbe, specularUsesLAndVFromThePoint) {
    // Light at (1.5, 2, 0), so at the origin L = (0.6, 0.8, 0) and V = +y: R = (-0.6, 0.8, 0),
    // R.V = 0.8; H = normalize(L + V). Both terms scaled by att(2.5) = 1 / 1.5625.
    const SceneText text = shinyGround(pointLight({1.5f, 2, 0}, {1, 0.1f, 0.05f}),
                                       R"({ "ke": [0.05, 0.1, 0.15], "ka": [0.2, 0.3, 0.4], "kd": [0.3, 0.2, 0.1],
                                            "ks": [0.6, 0.7, 0.8], "shininess": 8 })");
    const scene::Scene s = parseText(text);
    const scene::Material& m = s.materials[0];
    const glm::vec3 Ld = s.lights[0].intensity, L{0.6f, 0.8f, 0.0f}, V{0, 1, 0};
    const float att = 1.0f / 1.5625f;
    const glm::vec3 base = m.ke + m.ka * s.ambient + att * m.kd * Ld * 0.8f;
    const float blinn = std::pow(glm::normalize(L + V).y, 8.0f);
    EXPECT_TRUE(near(render(text, ShadingMode::Phong).center(), toUnorm8(base + att * m.ks * Ld * std::pow(0.8f, 8.0f))));
    EXPECT_TRUE(near(render(text, ShadingMode::Blinn).center(), toUnorm8(base + att * m.ks * Ld * blinn)));
}

TEST_F(PointLightProbe, specularAlongARowHasVFromEachPointToTheEye) {
    // Away from the centre V tilts towards the eye at (0, 6, 0): the highlight sits where
    // N.H peaks, between the light's foot and the camera's.
    const SceneText text = shinyGround(pointLight({1, 1, 0}, {1, 0, 0.1f}),
                                       R"({ "ke": [0, 0, 0], "ka": [0.1, 0.1, 0.1], "kd": [0.2, 0.2, 0.2],
                                            "ks": [0.7, 0.7, 0.7], "shininess": 20 })");
    const scene::Scene s = parseText(text);
    const scene::Material& m = s.materials[0];
    const scene::Light& light = s.lights[0];
    const Pixels p = render(text, ShadingMode::Blinn);
    for (uint32_t x = 0; x < kSize; x += 4) {
        const glm::vec3 P = seenOnPlane(s, kSize, kSize, x, kSize / 2);
        const float d = glm::length(light.position - P), att = attenuation(light.attenuation, d);
        const glm::vec3 L = (light.position - P) / d, V = glm::normalize(kGroundEye - P);
        const float spec = std::pow(std::max(0.0f, glm::normalize(L + V).y), m.shininess);
        const glm::vec3 expected = diffuseOnGround(s, P) + att * m.ks * light.intensity * spec;
        EXPECT_TRUE(near(p.at(x, kSize / 2), toUnorm8(expected))) << "pixel " << x << " at x = " << P.x;
    }
}

TEST_F(PointLightProbe, gouraudLightsEachVertexAndInterpolates) {
    // The built-in plane has its vertices at the corners (+-10, 0, +-10): per vertex, the
    // centre (on a diagonal, midway between two corners at the same d) is the corners'
    // value, far dimmer than the foot's. That is what GL's per-vertex lighting does.
    const SceneText text = groundUnder(pointLight({0, 2, 0}, {1, 0.5f, 0.25f}, "[1, 1, 1]"));
    const scene::Scene s = parseText(text);
    const glm::vec3 corner = diffuseOnGround(s, {10, 0, 10});
    EXPECT_TRUE(near(render(text, ShadingMode::Diffuse, Interpolation::Gouraud).center(), toUnorm8(corner)));
    EXPECT_GT(toUnorm8(diffuseOnGround(s, {0, 0, 0})).r - toUnorm8(corner).r, 30) << "the probe could not tell them apart";
}

class PointLightGrid : public TempDirTest {};

TEST_F(PointLightGrid, gouraudOnAFineGridConvergesToThePerFragmentValue) {
    // A 4 x 4 plane cut into 64 x 64 cells (a vertex every 1/16): the centre pixel sees the
    // vertex at the origin, exactly the foot's value; along the row the interpolated
    // vertex values stay within 1/255 of the closed form at each pixel's point.
    writeGridObj(dir / "grid.obj", 4.0f, 64);
    SceneText text = groundUnder(pointLight({0.2f, 1.5f, 0}, {1, 0.5f, 0.25f}, "[1.5, 1.2, 0.9]"));
    text.children = R"({ "geometry": [ { "mesh": { "obj": ")" + (dir / "grid.obj").string() + R"(" }, "material": "m" } ] })";
    const scene::Scene s = parseText(text);
    const Pixels gouraud = render(text, ShadingMode::Diffuse, Interpolation::Gouraud);
    const Pixels phong = render(text, ShadingMode::Diffuse, Interpolation::Phong);
    EXPECT_TRUE(near(gouraud.center(), toUnorm8(diffuseOnGround(s, {0, 0, 0}))));
    for (uint32_t x = 0; x < kSize; x += 2) {
        const glm::vec3 P = seenOnPlane(s, kSize, kSize, x, kSize / 2);
        EXPECT_TRUE(near(gouraud.at(x, kSize / 2), toUnorm8(diffuseOnGround(s, P)))) << "gouraud, pixel " << x;
        EXPECT_TRUE(near(phong.at(x, kSize / 2), toUnorm8(diffuseOnGround(s, P)))) << "phong, pixel " << x;
    }
}

}  // namespace
}  // namespace vkphong::test
