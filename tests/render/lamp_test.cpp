// The lamp in the arm (assets/scenes/robot_arm_lamp.json): a spot in a node under the
// lower arm, placed by the matrix stack. For two poses the test puts the lamp where
// forward kinematics in closed form puts it (not by calling traverse):
//     in the arm's plane, joint 2 at (0, h1) + h2 (-sin phi, cos phi), the lower arm along
//     u = (-sin(phi + psi), cos(phi + psi)), the lamp at joint 2 + (h3 + 0.12) u shining
//     along u; then all of it turned by theta about y.
// The pixel seeing the point where the lamp's axis meets the ground is lit as the closed
// form says (within 1/255), a pixel 6 degrees beyond the cone is unlit, and the first
// pose's lit pixel is unlit in the second pose.
#include "gpu_environment.h"
#include "light_reference.h"

#include "scenefile/loader.h"

#include <cmath>

namespace vkphong::test {
namespace {

constexpr uint32_t kWidth = 200, kHeight = 150;

struct Pose {
    float theta, phi, psi;
};

struct Lamp {
    glm::vec3 position, direction;
};

glm::vec3 turnedByTheta(glm::vec2 armPlane, float theta) {
    const float t = glm::radians(theta);
    return {armPlane.x * std::cos(t), armPlane.y, -armPlane.x * std::sin(t)};
}

Lamp forwardKinematics(const Pose& p, float h1, float h2, float h3) {
    const float phi = glm::radians(p.phi), bend = glm::radians(p.phi + p.psi);
    const glm::vec2 joint2 = glm::vec2(0, h1) + h2 * glm::vec2(-std::sin(phi), std::cos(phi));
    const glm::vec2 u{-std::sin(bend), std::cos(bend)};
    return {turnedByTheta(joint2 + (h3 + 0.12f) * u, p.theta), turnedByTheta(u, p.theta)};
}

float& parameter(scene::Scene& s, const std::string& name) {
    for (scene::Parameter& p : s.parameters)
        if (p.name == name) return p.value;
    throw std::out_of_range(name);
}

// The ground's closed form at P under the lamp and the scene's directional light.
glm::vec3 groundAt(const scene::Scene& s, const Lamp& lamp, glm::vec3 P, const scene::Light& spot) {
    const scene::Material& ground = s.materials.at(0);
    const scene::Light& sun = s.lights.at(0);
    const glm::vec3 L = glm::normalize(lamp.position - P);
    const float d = glm::length(lamp.position - P), c = glm::dot(-L, lamp.direction);
    const float spotFactor = c >= std::cos(glm::radians(spot.cutoff)) ? std::pow(c, spot.exponent) : 0.0f;
    return ground.ka * s.ambient + ground.kd * sun.intensity * sun.toLight.y +
           ground.kd * spot.intensity * L.y * attenuation(spot.attenuation, d) * spotFactor;
}

glm::ivec2 nearestPixel(const scene::Scene& s, glm::vec3 world) {
    const glm::vec2 p = glm::round(pixelOf(s, kWidth, kHeight, world));
    return {int(p.x), int(p.y)};
}

class LampInTheArm : public ValidatedTest {};

TEST_F(LampInTheArm, theLitSpotIsWhereForwardKinematicsPointsTheLamp) {
    scene::Scene s = scenefile::loadScene(VKPHONG_SCENES "/robot_arm_lamp.json");
    const float h1 = parameter(s, "h1"), h2 = parameter(s, "h2"), h3 = parameter(s, "h3");
    const scene::Light spot = s.root.children.at(1).children.at(0).children.at(0).children.at(0).lights.at(0);
    ASSERT_EQ(spot.type, scene::Light::Type::Spot);
    const scene::Material& ground = s.materials.at(0);
    const glm::vec3 unlitGround = ground.ka * s.ambient + ground.kd * s.lights.at(0).intensity * s.lights.at(0).toLight.y;
    glm::ivec2 previous{-1, -1};
    for (const Pose& pose : {Pose{-40, 40, 95}, Pose{35, 25, 110}}) {
        SCOPED_TRACE(testing::Message() << "theta " << pose.theta << " phi " << pose.phi << " psi " << pose.psi);
        parameter(s, "theta") = pose.theta;
        parameter(s, "phi") = pose.phi;
        parameter(s, "psi") = pose.psi;
        const Lamp lamp = forwardKinematics(pose, h1, h2, h3);
        ASSERT_LT(lamp.direction.y, 0.0f) << "the lamp must point at the ground";
        const glm::vec3 hit = lamp.position - lamp.direction * (lamp.position.y / lamp.direction.y);
        const Pixels image = renderScene(s, {.width = kWidth, .height = kHeight});

        const glm::ivec2 lit = nearestPixel(s, hit);
        const glm::vec3 seen = seenOnPlane(s, kWidth, kHeight, uint32_t(lit.x), uint32_t(lit.y));
        EXPECT_TRUE(near(image.at(uint32_t(lit.x), uint32_t(lit.y)), toUnorm8(groundAt(s, lamp, seen, spot))));
        EXPECT_GT(toUnorm8(groundAt(s, lamp, seen, spot)).r - toUnorm8(unlitGround).r, 60) << "a faint spot proves little";

        // 6 degrees beyond the cone, turned in the vertical plane of the axis (downwards).
        const glm::vec3 across = glm::normalize(glm::cross(glm::cross(lamp.direction, glm::vec3(0, 1, 0)), lamp.direction));
        const glm::vec3 outside = turnedTowards(lamp.direction, across.y < 0 ? across : -across, spot.cutoff + 6.0f);
        const glm::ivec2 dark = nearestPixel(s, lamp.position - outside * (lamp.position.y / outside.y));
        EXPECT_TRUE(near(image.at(uint32_t(dark.x), uint32_t(dark.y)), toUnorm8(unlitGround)));
        if (previous.x >= 0) {  // the first pose's spot has moved away
            EXPECT_TRUE(near(image.at(uint32_t(previous.x), uint32_t(previous.y)), toUnorm8(unlitGround)));
        }
        previous = lit;
    }
}

}  // namespace
}  // namespace vkphong::test
