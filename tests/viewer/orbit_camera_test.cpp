// The turntable camera on synthetic drags: orbit angles against closed-form rotations,
// the pitch limit at the poles, dolly limits, pan that keeps the grabbed point under
// the cursor, and reset back to the scene camera.
#include "scene/matrix_stack.h"
#include "viewer/orbit_camera.h"

#include "test_util.h"

#include <cmath>

namespace vkphong::viewer {
namespace {

using test::expectNear;
using test::rad;

scene::Camera camera(glm::vec3 eye, glm::vec3 center, glm::vec3 up) {
    scene::Camera c;
    c.eye = eye;
    c.center = center;
    c.up = up;
    c.fovy = 40.0f;
    c.near = 0.1f;
    c.far = 100.0f;
    return c;
}

// The robot arm scene's camera: an oblique view, not aligned with any axis.
const scene::Camera kArm = camera({6, 5, 9}, {0, 2, 0}, {0, 1, 0});
const scene::Camera kFront = camera({0, 0, 5}, {0, 0, 0}, {0, 1, 0});

void expectCamera(const scene::Camera& actual, const scene::Camera& expected, double tolerance) {
    expectNear(actual.eye, glm::dvec3(expected.eye), tolerance);
    expectNear(actual.center, glm::dvec3(expected.center), tolerance);
    expectNear(actual.up, glm::dvec3(expected.up), 0.0);
    EXPECT_EQ(actual.fovy, expected.fovy);
    EXPECT_EQ(actual.near, expected.near);
    EXPECT_EQ(actual.far, expected.far);
}

glm::dvec3 offset(const scene::Camera& c) { return glm::dvec3(c.eye - c.center); }

TEST(OrbitCamera, startsAtTheSceneCamera) {
    const OrbitCamera orbit(kArm);
    expectCamera(orbit.camera(), kArm, 1e-5);
    EXPECT_EQ(orbit.yawDegrees(), 0.0f);
    EXPECT_NEAR(orbit.pitchDegrees(), std::atan2(3.0, std::sqrt(36.0 + 81.0)) * 180.0 / std::numbers::pi, 1e-4);
    EXPECT_NEAR(orbit.distance(), std::sqrt(36.0 + 9.0 + 81.0), 1e-5);
}

TEST(OrbitCamera, dragRightBy360PixelsMovesTheEyeFromPlusZToPlusX) {
    OrbitCamera orbit(kFront);
    orbit.orbit(360.0f, 0.0f);  // 90 degrees: the camera goes to its right, +x
    EXPECT_NEAR(orbit.yawDegrees(), 90.0, 1e-5);
    expectNear(orbit.camera().eye, glm::dvec3(5, 0, 0), 1e-5);
    orbit.orbit(-720.0f, 0.0f);
    expectNear(orbit.camera().eye, glm::dvec3(-5, 0, 0), 1e-5);
}

TEST(OrbitCamera, horizontalDragRotatesTheEyeAboutUpThroughTheCentreByDOverFourDegrees) {
    for (const float dx : {1.0f, 100.0f, -37.0f, 500.0f}) {
        SCOPED_TRACE(testing::Message() << "dx " << dx);
        OrbitCamera orbit(kArm);
        orbit.orbit(dx, 0.0f);
        const double degrees = dx * 0.25;
        EXPECT_NEAR(orbit.yawDegrees(), degrees, 1e-4);
        const glm::dvec4 rotated = test::Ry(degrees) * glm::dvec4(offset(kArm), 0.0);
        expectNear(orbit.camera().eye, glm::dvec3(kArm.center) + glm::dvec3(rotated), 1e-5);
        expectNear(orbit.camera().center, glm::dvec3(kArm.center), 0.0);
        EXPECT_NEAR(glm::length(offset(orbit.camera())), glm::length(offset(kArm)), 1e-5);
    }
}

TEST(OrbitCamera, dragUpBy120PixelsRaisesTheEyeBy30Degrees) {
    OrbitCamera orbit(kFront);
    orbit.orbit(0.0f, -120.0f);  // window y is down: dy < 0 is a drag up
    EXPECT_NEAR(orbit.pitchDegrees(), 30.0, 1e-5);
    expectNear(orbit.camera().eye, glm::dvec3(0, 5 * std::sin(rad(30)), 5 * std::cos(rad(30))), 1e-5);
    orbit.orbit(0.0f, 200.0f);
    EXPECT_NEAR(orbit.pitchDegrees(), -20.0, 1e-5);
    expectNear(orbit.camera().eye, glm::dvec3(0, -5 * std::sin(rad(20)), 5 * std::cos(rad(20))), 1e-5);
}

TEST(OrbitCamera, verticalDragChangesPitchByDOverFourAndKeepsYawAndDistance) {
    OrbitCamera orbit(kArm);
    const float pitch = orbit.pitchDegrees();
    orbit.orbit(0.0f, 40.0f);
    EXPECT_NEAR(orbit.pitchDegrees(), pitch - 10.0f, 1e-4);
    EXPECT_EQ(orbit.yawDegrees(), 0.0f);
    EXPECT_NEAR(glm::length(offset(orbit.camera())), glm::length(offset(kArm)), 1e-5);
}

// The eye stays on the same side of up, the right vector keeps its direction, and the
// view never becomes parallel to up: lookAt stays well defined and does not flip.
void expectNoFlipAt(const OrbitCamera& orbit, double pitchSign) {
    const scene::Camera c = orbit.camera();
    EXPECT_NEAR(orbit.pitchDegrees(), pitchSign * OrbitCamera::kMaxPitchDegrees, 1e-5);
    expectNear(c.up, glm::dvec3(0, 1, 0), 0.0);
    const glm::dvec3 o = offset(c);
    EXPECT_NEAR(o.y, pitchSign * 5 * std::sin(rad(89)), 1e-5);
    EXPECT_GT(o.z, 0.0) << "the eye stays on its side of the pole";
    const glm::dvec3 forward = glm::normalize(-o);
    EXPECT_NEAR(glm::length(glm::cross(forward, glm::dvec3(0, 1, 0))), std::cos(rad(89)), 1e-5);
    const glm::mat4 view = scene::lookAt(c.eye, c.center, c.up);
    expectNear(glm::vec3(view[0][0], view[1][0], view[2][0]), glm::dvec3(1, 0, 0), 1e-5);
}

TEST(OrbitCamera, draggingUpFarStopsShortOfThePoleWithoutFlipping) {
    OrbitCamera orbit(kFront);
    orbit.orbit(0.0f, -10000.0f);
    expectNoFlipAt(orbit, +1);
    for (int i = 0; i < 100; ++i) orbit.orbit(0.0f, -7.0f);
    expectNoFlipAt(orbit, +1);
}

TEST(OrbitCamera, draggingDownFarStopsShortOfThePoleWithoutFlipping) {
    OrbitCamera orbit(kFront);
    orbit.orbit(0.0f, 10000.0f);
    expectNoFlipAt(orbit, -1);
    for (int i = 0; i < 100; ++i) orbit.orbit(0.0f, 7.0f);
    expectNoFlipAt(orbit, -1);
}

TEST(OrbitCamera, dollyInByOneStepScalesTheDistanceByPointNine) {
    OrbitCamera orbit(kArm);
    const glm::dvec3 before = offset(orbit.camera());
    orbit.dolly(1.0f);
    expectNear(offset(orbit.camera()), before * 0.9, 1e-5);
    orbit.dolly(-2.0f);
    expectNear(offset(orbit.camera()), before / 0.9, 1e-5);
}

TEST(OrbitCamera, dollyInByManyStepsNeverReachesTheCentre) {
    OrbitCamera orbit(kArm);
    const glm::vec3 forward = glm::normalize(kArm.center - kArm.eye);
    for (int i = 0; i < 1000; ++i) orbit.dolly(3.0f);
    orbit.dolly(1e9f);
    const scene::Camera c = orbit.camera();
    EXPECT_GT(orbit.distance(), 0.0f);
    EXPECT_NEAR(orbit.distance(), 0.01 * std::sqrt(126.0), 1e-6);
    EXPECT_EQ(orbit.distance(), orbit.minDistance());
    EXPECT_GT(glm::dot(c.center - c.eye, forward), 0.0f) << "the centre stays in front of the eye";
    expectNear(glm::normalize(c.center - c.eye), glm::dvec3(forward), 1e-5);
}

TEST(OrbitCamera, dollyOutClampsAtHalfTheFarPlane) {
    OrbitCamera orbit(kArm);  // 100x the distance (1122) is beyond far/2 = 50
    for (int i = 0; i < 1000; ++i) orbit.dolly(-3.0f);
    EXPECT_EQ(orbit.distance(), 50.0f);
    EXPECT_EQ(orbit.maxDistance(), 50.0f);
    scene::Camera wide = kFront;
    wide.far = 10000.0f;
    OrbitCamera far(wide);  // now 100x the distance is the nearer limit
    far.dolly(-1e6f);
    EXPECT_EQ(far.distance(), 500.0f);
}

TEST(OrbitCamera, panMovesCentreAndEyeByTheSameVectorAcrossTheView) {
    const float height = 600.0f, dx = 40.0f;
    OrbitCamera orbit(kArm);
    orbit.pan(dx, 0.0f, height);
    const scene::Camera c = orbit.camera();
    const glm::dvec3 moved = glm::dvec3(c.center - kArm.center);
    expectNear(glm::dvec3(c.eye - kArm.eye), moved, 1e-5);
    const double worldPerPixel = 2 * std::sqrt(126.0) * std::tan(rad(20)) / height;
    EXPECT_NEAR(glm::length(moved), dx * worldPerPixel, 1e-5);
    const glm::dvec3 forward = glm::normalize(glm::dvec3(kArm.center - kArm.eye));
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0, 1, 0)));
    expectNear(moved, -dx * worldPerPixel * right, 1e-5);  // the camera goes left, the scene right
}

TEST(OrbitCamera, panKeepsTheGrabbedPointAtTheCentreDepthUnderTheCursor) {
    const float width = 800.0f, height = 600.0f, dx = 55.0f, dy = -30.0f;
    OrbitCamera orbit(kArm);
    orbit.orbit(90.0f, 40.0f);
    const glm::vec3 grabbed = orbit.camera().center;  // under the cursor at the image centre
    orbit.pan(dx, dy, height);
    const scene::Camera c = orbit.camera();
    const glm::vec4 clip =
        scene::perspective(c.fovy, width / height, c.near, c.far) * scene::lookAt(c.eye, c.center, c.up) * glm::vec4(grabbed, 1);
    // Vulkan NDC: +y is down the image, like window coordinates.
    EXPECT_NEAR(clip.x / clip.w * width / 2, dx, 1e-3);
    EXPECT_NEAR(clip.y / clip.w * height / 2, dy, 1e-3);
}

TEST(OrbitCamera, panWithoutAViewportHeightDoesNothing) {
    OrbitCamera orbit(kArm);
    orbit.pan(10.0f, 10.0f, 0.0f);
    expectCamera(orbit.camera(), kArm, 1e-5);
}

TEST(OrbitCamera, resetRestoresTheSceneCameraAfterOrbitPanAndDolly) {
    OrbitCamera orbit(kArm);
    orbit.orbit(321.0f, -77.0f);
    orbit.pan(-12.0f, 48.0f, 480.0f);
    orbit.dolly(4.5f);
    orbit.orbit(0.0f, 10000.0f);
    orbit.reset();
    expectCamera(orbit.camera(), kArm, 1e-5);
    EXPECT_EQ(orbit.yawDegrees(), 0.0f);
}

// "Frame all": the framed camera is given back as it is until the next move, whose
// eye then follows yaw, pitch and the new distance with the framed near and far; the
// dolly limits come from the framed distance; reset goes back to the scene camera.
TEST(OrbitCamera, frameTakesTheFittedCameraAsItsBaseUntilReset) {
    OrbitCamera orbit(kArm);
    orbit.orbit(80.0f, -20.0f);
    const scene::Camera now = orbit.camera();
    const glm::vec3 toEye = glm::normalize(now.eye - now.center);
    scene::Camera fitted = now;  // what fitCamera gives: the same direction, a new centre, distance, near and far
    fitted.center = {100.0f, -4.0f, 30.0f};
    fitted.eye = fitted.center + 400.0f * toEye;
    fitted.near = 390.0f;
    fitted.far = 410.0f;
    orbit.frame(fitted);
    expectCamera(orbit.camera(), fitted, 0.0);
    EXPECT_EQ(orbit.yawDegrees(), 20.0f);
    EXPECT_NEAR(orbit.distance(), 400.0, 1e-3);
    EXPECT_NEAR(orbit.minDistance(), 4.0, 1e-4);
    EXPECT_NEAR(orbit.maxDistance(), 400.0, 1e-3) << "half the far plane is nearer than the eye";
    orbit.dolly(1.0f);
    const scene::Camera moved = orbit.camera();
    expectNear(moved.center, glm::dvec3(fitted.center), 0.0);
    expectNear(offset(moved), 0.9 * glm::dvec3(fitted.eye - fitted.center), 1e-2);
    EXPECT_EQ(moved.near, 390.0f);
    EXPECT_EQ(moved.far, 410.0f);
    orbit.reset();
    expectCamera(orbit.camera(), kArm, 0.0);
    EXPECT_NEAR(orbit.maxDistance(), 50.0, 1e-6);
}

TEST(OrbitCamera, worksAboutAZUpVector) {
    const scene::Camera zUp = camera({5, 0, 0}, {1, 1, 1}, {0, 0, 2});  // up need not be unit
    OrbitCamera orbit(zUp);
    expectCamera(orbit.camera(), zUp, 1e-5);
    orbit.orbit(360.0f, 0.0f);  // 90 degrees about +z: the eye goes to its right, +y
    const glm::dvec4 rotated = test::Rz(90) * glm::dvec4(offset(zUp), 0.0);
    expectNear(orbit.camera().eye, glm::dvec3(1, 1, 1) + glm::dvec3(rotated), 1e-5);
    orbit.orbit(0.0f, -10000.0f);
    EXPECT_NEAR(orbit.pitchDegrees(), 89.0, 1e-5);
    const glm::dvec3 o = offset(orbit.camera());
    EXPECT_NEAR(o.z, glm::length(offset(zUp)) * std::sin(rad(89)), 1e-5);
    expectNear(orbit.camera().up, glm::dvec3(0, 0, 2), 0.0);
    orbit.reset();
    expectCamera(orbit.camera(), zUp, 1e-5);
}

}  // namespace
}  // namespace vkphong::viewer
