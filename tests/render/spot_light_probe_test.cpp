// Spot lights against the closed form (GL 2.1, section 2.14.1), within 1/255:
//     spot = max(0, -L.D)^exponent where the angle between -L and D is within cutoff,
//            0 outside (only ke + ka La remain), 1 with a cutoff of 180.
// The camera looks straight down at a face-on plane; a spot at (0, h, 0) whose D is
// tilted by alpha from straight down puts the centre pixel (the origin) alpha off its axis.
#include "gpu_environment.h"
#include "light_reference.h"
#include "scene_text.h"

#include <cmath>

namespace vkphong::test {
namespace {

constexpr uint32_t kSize = 65;
const glm::vec3 kDown{0, -1, 0}, kRight{1, 0, 0};

std::string spotLight(float h, glm::vec3 direction, float cutoff, float exponent,
                      const std::string& intensity = "[0.8, 0.6, 0.4]") {
    return R"({ "type": "spot", "position": [0, )" + std::to_string(h) + R"(, 0], "direction": )" + json(direction) +
           R"(, "cutoff": )" + std::to_string(cutoff) + R"(, "exponent": )" + std::to_string(exponent) +
           R"(, "intensity": )" + intensity + R"(, "attenuation": [1, 0.1, 0] })";
}

// The spot at height 2, D tilted by alpha degrees towards +x: the origin is alpha off axis.
SceneText tilted(float alpha, float cutoff, float exponent) {
    return groundUnder(spotLight(2, turnedTowards(kDown, kRight, alpha), cutoff, exponent));
}

glm::ivec3 centre(const SceneText& text) { return renderJson(text.json(), {.width = kSize, .height = kSize}).center(); }

// ke + ka La + kd Ld att(2) factor at the origin: N.L = 1 there.
glm::vec3 atOrigin(const scene::Scene& s, float factor) {
    const scene::Material& m = s.materials[0];
    return m.ke + m.ka * s.ambient + m.kd * s.lights[0].intensity * factor / 1.2f;  // att(2) = 1 / (1 + 0.2)
}

class SpotLightProbe : public ValidatedTest {};

TEST_F(SpotLightProbe, justInsideTheCutoffIsTheExponentsValueJustOutsideOnlyAmbient) {
    for (float exponent : {0.0f, 2.0f}) {
        const scene::Scene inside = parseText(tilted(29, 30, exponent));
        const float spot = std::pow(std::cos(glm::radians(29.0f)), exponent);
        EXPECT_TRUE(near(centre(tilted(29, 30, exponent)), toUnorm8(atOrigin(inside, spot)))) << "exponent " << exponent;
        const scene::Material& m = inside.materials[0];
        EXPECT_TRUE(near(centre(tilted(31, 30, exponent)), toUnorm8(m.ke + m.ka * inside.ambient)))
            << "exponent " << exponent;
    }
}

TEST_F(SpotLightProbe, theExponentFallsOffAsCosineToThePowerAtAKnownAngle) {
    // 20 degrees off axis, well inside a 60 degree cone: spot = cos(20)^e.
    for (float exponent : {1.0f, 8.0f, 32.0f}) {
        const SceneText text = tilted(20, 60, exponent);
        const float spot = std::pow(std::cos(glm::radians(20.0f)), exponent);
        EXPECT_TRUE(near(centre(text), toUnorm8(atOrigin(parseText(text), spot)))) << "exponent " << exponent;
    }
}

TEST_F(SpotLightProbe, aCutoffOf180IsNoConeWhereverDPoints) {
    // cutoff 180: spot = 1 even with D pointing up, away from the plane (GL's rule).
    const SceneText text = groundUnder(spotLight(2, {0, 1, 0}, 180, 50));
    EXPECT_TRUE(near(centre(text), toUnorm8(atOrigin(parseText(text), 1.0f))));
}

TEST_F(SpotLightProbe, alongARowTheConesEdgeIsWhereTheAngleReachesTheCutoff) {
    // D straight down, cutoff 20: the lit disc has radius 2 tan 20 = 0.73 on the ground.
    // Each pixel of the centre row is checked at its own point; the pixels within half a
    // degree of the edge (where one pixel's footprint straddles it) are skipped.
    const SceneText text = groundUnder(spotLight(2, kDown, 20, 4, "[1, 1, 1]"));
    const scene::Scene s = parseText(text);
    const Pixels p = renderJson(text.json(), {.width = kSize, .height = kSize});
    int lit = 0, dark = 0;
    for (uint32_t x = 0; x < kSize; ++x) {
        const glm::vec3 P = seenOnPlane(s, kSize, kSize, x, kSize / 2);
        const float angle = glm::degrees(std::acos(glm::dot(glm::normalize(P - s.lights[0].position), kDown)));
        if (std::abs(angle - 20.0f) < 0.5f) continue;
        (angle < 20.0f ? lit : dark) += 1;
        EXPECT_TRUE(near(p.at(x, kSize / 2), toUnorm8(diffuseOnGround(s, P)))) << "pixel " << x << ", " << angle << " deg";
    }
    EXPECT_GT(lit, 10);
    EXPECT_GT(dark, 10);
}

}  // namespace
}  // namespace vkphong::test
