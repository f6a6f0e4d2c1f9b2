// The matrix stack against closed forms: the lecture's robot arm, glRotate's formula,
// gluLookAt and gluPerspective adapted to Vulkan's clip space.
#include "scene/matrix_stack.h"

#include "test_util.h"

#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <stdexcept>

namespace vkphong::scene {
namespace {

using test::expectNear;
using test::rad;
using test::Ry;
using test::Rz;
using test::T;

struct ArmPose {
    double theta, phi, psi;
};
constexpr double h1 = 1.5, h2 = 2.0, h3 = 1.25;
constexpr ArmPose kPoses[] = {{0, 0, 0}, {30, 45, -60}, {-120, 90, 90}, {200, -33, 17.5}, {90, 180, -45}};

// The OpenGL calls of the lecture's robot arm, up to the lower arm.
glm::mat4 lowerArmFromStack(const ArmPose& p) {
    MatrixStack stack;
    stack.rotate(static_cast<float>(p.theta), {0, 1, 0});
    stack.translate({0, static_cast<float>(h1), 0});
    stack.rotate(static_cast<float>(p.phi), {0, 0, 1});
    stack.translate({0, static_cast<float>(h2), 0});
    stack.rotate(static_cast<float>(p.psi), {0, 0, 1});
    return stack.top();
}

TEST(MatrixStack, robotArmLowerArmMatrixEqualsClosedFormProduct) {
    for (const ArmPose& p : kPoses) {
        SCOPED_TRACE(testing::Message() << "theta " << p.theta << " phi " << p.phi << " psi " << p.psi);
        const glm::dmat4 expected = Ry(p.theta) * T(0, h1, 0) * Rz(p.phi) * T(0, h2, 0) * Rz(p.psi);
        expectNear(lowerArmFromStack(p), expected, 1e-5);
    }
}

TEST(MatrixStack, robotArmTipLandsWhereForwardKinematicsPutsIt) {
    for (const ArmPose& p : kPoses) {
        SCOPED_TRACE(testing::Message() << "theta " << p.theta << " phi " << p.phi << " psi " << p.psi);
        // In the arm's plane (before the base turns), then turned about y by theta.
        const double x = -h2 * std::sin(rad(p.phi)) - h3 * std::sin(rad(p.phi + p.psi));
        const double y = h1 + h2 * std::cos(rad(p.phi)) + h3 * std::cos(rad(p.phi + p.psi));
        const glm::dvec3 expected(std::cos(rad(p.theta)) * x, y, -std::sin(rad(p.theta)) * x);
        const glm::vec4 tip = lowerArmFromStack(p) * glm::vec4(0, static_cast<float>(h3), 0, 1);
        expectNear(glm::vec3(tip), expected, 1e-5);
        EXPECT_FLOAT_EQ(tip.w, 1.0f);
    }
}

TEST(MatrixStack, startsWithOneIdentityMatrix) {
    const MatrixStack stack;
    EXPECT_EQ(stack.depth(), 1u);
    EXPECT_TRUE(stack.top() == glm::mat4(1.0f));
}

TEST(MatrixStack, popRestoresTheSavedMatrixBitForBit) {
    MatrixStack stack;
    stack.rotate(33.0f, {1, 1, 0});
    stack.translate({0.1f, 0.2f, 0.3f});
    const glm::mat4 saved = stack.top();
    stack.push();
    EXPECT_EQ(stack.depth(), 2u);
    EXPECT_EQ(std::memcmp(&stack.top(), &saved, sizeof saved), 0) << "push duplicates the top";
    stack.rotate(71.0f, {0.3f, -2, 5});
    stack.scale({3, 0.5f, -1});
    stack.translate({7, 8, 9});
    stack.pop();
    EXPECT_EQ(stack.depth(), 1u);
    EXPECT_EQ(std::memcmp(&stack.top(), &saved, sizeof saved), 0);
}

TEST(MatrixStack, popOfTheLastMatrixThrowsLogicError) {
    MatrixStack stack;
    EXPECT_THROW(stack.pop(), std::logic_error);
    stack.push();
    stack.pop();
    EXPECT_THROW(stack.pop(), std::logic_error);
    EXPECT_EQ(stack.depth(), 1u);
}

TEST(MatrixStack, loadIdentityResetsOnlyTheTop) {
    MatrixStack stack;
    stack.translate({1, 2, 3});
    stack.push();
    stack.loadIdentity();
    EXPECT_TRUE(stack.top() == glm::mat4(1.0f));
    stack.pop();
    expectNear(stack.top(), T(1, 2, 3), 0.0);
}

TEST(MatrixStack, operationsConcatenateOnTheRight) {
    MatrixStack stack;
    stack.translate({1, 2, 3});
    stack.scale({2, 3, 4});
    stack.rotate(90.0f, {0, 0, 1});
    const glm::dmat4 m = glm::dmat4(test::rows(0.5, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1));
    stack.multiply(glm::mat4(m));
    expectNear(stack.top(), T(1, 2, 3) * test::S(2, 3, 4) * Rz(90) * m, 1e-6);
    // The last operation acts first on a point: (1,0,0) -> (0.5,0,0) -> (0,0.5,0) -> (0,1.5,0) -> (1,3.5,3).
    expectNear(glm::vec3(stack.top() * glm::vec4(1, 0, 0, 1)), glm::dvec3(1, 3.5, 3), 1e-6);
}

// glRotate's man page: with c = cos(angle), s = sin(angle), (x, y, z) the unit axis,
//   x²(1-c)+c   xy(1-c)-zs  xz(1-c)+ys  0
//   yx(1-c)+zs  y²(1-c)+c   yz(1-c)-xs  0
//   xz(1-c)-ys  yz(1-c)+xs  z²(1-c)+c   0
//   0           0           0           1
glm::dmat4 glRotateManPage(double degrees, double ax, double ay, double az) {
    const double n = std::sqrt(ax * ax + ay * ay + az * az);
    const double x = ax / n, y = ay / n, z = az / n;
    const double c = std::cos(rad(degrees)), s = std::sin(rad(degrees));
    return test::rows(x * x * (1 - c) + c, x * y * (1 - c) - z * s, x * z * (1 - c) + y * s, 0,  //
                      y * x * (1 - c) + z * s, y * y * (1 - c) + c, y * z * (1 - c) - x * s, 0,  //
                      x * z * (1 - c) - y * s, y * z * (1 - c) + x * s, z * z * (1 - c) + c, 0,  //
                      0, 0, 0, 1);
}

TEST(Rotation, arbitraryAxisMatchesGlRotateFormulaEntryByEntry) {
    expectNear(rotation(37.0f, {1, 2, 3}), glRotateManPage(37, 1, 2, 3), 1e-6);
    expectNear(rotation(-123.5f, {-0.2f, 0.9f, 0.4f}), glRotateManPage(-123.5, -0.2, 0.9, 0.4), 1e-6);
}

TEST(Rotation, coordinateAxesMatchTheTextbookMatrices) {
    expectNear(rotation(25.0f, {1, 0, 0}), test::Rx(25), 1e-6);
    expectNear(rotation(25.0f, {0, 1, 0}), Ry(25), 1e-6);
    expectNear(rotation(25.0f, {0, 0, 1}), Rz(25), 1e-6);
}

TEST(Rotation, nonUnitAxisEqualsUnitAxisResult) {
    const glm::vec3 unit = glm::normalize(glm::vec3(1, 2, 3));
    expectNear(rotation(37.0f, {10, 20, 30}), rotation(37.0f, unit), 1e-6);
    expectNear(rotation(37.0f, {0.01f, 0.02f, 0.03f}), rotation(37.0f, unit), 1e-6);
    MatrixStack stack;
    stack.rotate(37.0f, {10, 20, 30});
    expectNear(stack.top(), glRotateManPage(37, 1, 2, 3), 1e-6);
}

TEST(Rotation, zeroAxisThrowsInvalidArgument) {
    EXPECT_THROW(rotation(30.0f, {0, 0, 0}), std::invalid_argument);
    MatrixStack stack;
    EXPECT_THROW(stack.rotate(30.0f, {0, 0, 0}), std::invalid_argument);
    EXPECT_TRUE(stack.top() == glm::mat4(1.0f)) << "a refused rotation leaves the top alone";
}

TEST(LookAt, sendsEyeToOriginAndCenterOntoNegativeZ) {
    const glm::vec3 eye(6, 5, 9), center(0, 2, 0), up(0, 1, 0);
    const glm::mat4 view = lookAt(eye, center, up);
    expectNear(glm::vec3(view * glm::vec4(eye, 1)), glm::dvec3(0, 0, 0), 1e-5);
    const double distance = glm::length(glm::dvec3(center - eye));
    expectNear(glm::vec3(view * glm::vec4(center, 1)), glm::dvec3(0, 0, -distance), 1e-5);
    // World up stays up: a point above the centre has eye-space x = 0 and y > 0.
    const glm::vec4 above = view * glm::vec4(center + up, 1);
    EXPECT_NEAR(above.x, 0.0, 1e-5);
    EXPECT_GT(above.y, 0.0f);
    // A rigid motion: the 3x3 part is a rotation.
    expectNear(glm::mat3(view) * glm::transpose(glm::mat3(view)), glm::dmat3(1.0), 1e-6);
    EXPECT_NEAR(glm::determinant(glm::mat3(view)), 1.0, 1e-6);
}

TEST(LookAt, equalsGluLookAtAsGlmWritesIt) {
    const glm::vec3 eye(-3, 1, 2), center(1, 0.5f, -4), up(0.2f, 1, 0.1f);
    expectNear(lookAt(eye, center, up), glm::lookAtRH(eye, center, up), 1e-6);
}

TEST(Perspective, eyeSpaceUpGoesToNegativeNdcYWhichIsTheTopOfTheImage) {
    const glm::mat4 p = perspective(60.0f, 1.5f, 0.1f, 100.0f);
    const glm::vec4 clip = p * glm::vec4(0, 1, -5, 1);
    const double f = 1.0 / std::tan(rad(30));
    EXPECT_LT(clip.y / clip.w, 0.0f) << "Vulkan NDC y = -1 is the top row";
    EXPECT_NEAR(clip.y / clip.w, -f / 5.0, 1e-6);
    EXPECT_NEAR(clip.w, 5.0, 1e-6) << "w = -z_eye";
}

TEST(Perspective, frustumEdgesMapToNdcEdges) {
    const float fovy = 50.0f, aspect = 16.0f / 9.0f, near = 0.5f, far = 20.0f;
    const glm::mat4 p = perspective(fovy, aspect, near, far);
    const double z = -3.0, top = 3.0 * std::tan(rad(fovy / 2.0));
    const glm::vec4 topRight =
        p * glm::vec4(static_cast<float>(top * aspect), static_cast<float>(top), static_cast<float>(z), 1);
    EXPECT_NEAR(topRight.x / topRight.w, 1.0, 1e-5);
    EXPECT_NEAR(topRight.y / topRight.w, -1.0, 1e-5);
}

TEST(Perspective, nearPlaneGoesToDepthZeroAndFarPlaneToDepthOne) {
    const float near = 0.1f, far = 100.0f;
    const glm::mat4 p = perspective(45.0f, 1.0f, near, far);
    const glm::vec4 n = p * glm::vec4(0.01f, -0.02f, -near, 1);
    const glm::vec4 f = p * glm::vec4(3, 4, -far, 1);
    EXPECT_NEAR(n.z / n.w, 0.0, 1e-6);
    EXPECT_NEAR(f.z / f.w, 1.0, 1e-6);
    const glm::vec4 mid = p * glm::vec4(0, 0, -1, 1);
    const double expected = far / (far - near) * (1.0 - near / 1.0);  // depth of z_eye = -1
    EXPECT_NEAR(mid.z / mid.w, expected, 1e-6);
}

TEST(Perspective, equalsGlmZeroToOneProjectionWithYFlipped) {
    glm::mat4 expected = glm::perspectiveRH_ZO(glm::radians(40.0f), 1.25f, 0.1f, 100.0f);
    expected[1][1] = -expected[1][1];
    expectNear(perspective(40.0f, 1.25f, 0.1f, 100.0f), expected, 1e-6);
}

}  // namespace
}  // namespace vkphong::scene
