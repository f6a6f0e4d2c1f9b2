// The viewer's keys on synthetic presses, through the real key table and apply(): the
// same clamped calls the sliders make, selection wrapping, the shading modes, and the
// requests the frame loop acts on. No window.
#include "viewer/key_bindings.h"
#include "viewer/view_state.h"

#include "scene/camera_fit.h"
#include "scenefile/loader.h"

#include <GLFW/glfw3.h>

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <numbers>

namespace vkphong::viewer {
namespace {

using render::ShadingMode;

scene::Scene robotArm() { return scenefile::loadScene(std::filesystem::path(VKPHONG_SCENES) / "robot_arm.json"); }

scene::Scene withoutParameters() {
    return scenefile::parseScene(R"({ "format": "vkphong-scene/1",
        "camera": { "eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0] },
        "materials": { "grey": { "kd": [0.5, 0.5, 0.5] } },
        "root": { "geometry": [ { "mesh": "box", "material": "grey" } ] } })",
                             "view_state_test.json");
}

// Robot arm parameter order: theta, phi, psi, h1, h2, h3.
constexpr std::size_t kTheta = 0, kPsi = 2, kH1 = 3, kH3 = 5;

class Keys : public ::testing::Test {
protected:
    scene::Scene arm = robotArm();
    viewer::Controls controls{arm};
    ViewState view;

    Request press(int key, bool shift = false) {
        const KeyBinding* binding = bindingFor(key, shift);
        EXPECT_NE(binding, nullptr) << key;
        return binding ? apply(binding->action, view, controls) : Request::None;
    }
    float value(std::size_t i) const { return controls.parameterValues()[i]; }
};

TEST_F(Keys, digitKeysPickTheFiveShadingModes) {
    EXPECT_EQ(press(GLFW_KEY_0), Request::None);
    EXPECT_EQ(view.shading, ShadingMode::Emissive);
    press(GLFW_KEY_1);
    EXPECT_EQ(view.shading, ShadingMode::Ambient);
    press(GLFW_KEY_2);
    EXPECT_EQ(view.shading, ShadingMode::Diffuse);
    press(GLFW_KEY_3);
    EXPECT_EQ(view.shading, ShadingMode::Phong);
    press(GLFW_KEY_4, true);  // Shift+4 is still 4
    EXPECT_EQ(view.shading, ShadingMode::Blinn);
}

TEST_F(Keys, termKeyCyclesAllKeAmbientDiffuseSpecularAndBack) {
    using render::Term;
    for (const Term t : {Term::Emissive, Term::Ambient, Term::Diffuse, Term::Specular, Term::All}) {
        EXPECT_EQ(press(GLFW_KEY_T), Request::None);
        EXPECT_EQ(view.term, t);
    }
}

TEST_F(Keys, viewKeyCyclesLitDepthIdsAndBack) {
    for (const ViewMode m : {ViewMode::Depth, ViewMode::Ids, ViewMode::Color}) {
        press(GLFW_KEY_V);
        EXPECT_EQ(view.image, m);
    }
    EXPECT_EQ(parseViewMode("ids"), ViewMode::Ids);
    EXPECT_EQ(parseViewMode("normals"), std::nullopt);
}

TEST_F(Keys, commaAndPeriodStepTheDrawsBetweenNoneAndAll) {
    view.drawCount = 2;
    press(GLFW_KEY_PERIOD);
    EXPECT_EQ(view.drawLimit, std::nullopt) << "all of them is the end";
    press(GLFW_KEY_COMMA);
    EXPECT_EQ(view.drawLimit, 1u);
    press(GLFW_KEY_COMMA);
    press(GLFW_KEY_COMMA);
    EXPECT_EQ(view.drawLimit, 0u) << "stops at none";
    press(GLFW_KEY_PERIOD);
    press(GLFW_KEY_PERIOD);
    EXPECT_EQ(view.drawLimit, std::nullopt) << "back to all";
}

TEST_F(Keys, tabAndBracketsSelectTheNextAndPreviousParameterWrapping) {
    press(GLFW_KEY_TAB, true);
    EXPECT_EQ(view.selectedJoint, kH3) << "previous of the first is the last";
    press(GLFW_KEY_TAB);
    EXPECT_EQ(view.selectedJoint, 0u) << "next of the last is the first";
    press(GLFW_KEY_RIGHT_BRACKET);
    press(GLFW_KEY_TAB);
    EXPECT_EQ(view.selectedJoint, 2u);
    press(GLFW_KEY_LEFT_BRACKET);
    EXPECT_EQ(view.selectedJoint, 1u);
    press(GLFW_KEY_LEFT_BRACKET);
    press(GLFW_KEY_LEFT_BRACKET);
    EXPECT_EQ(view.selectedJoint, kH3);
    for (int i = 0; i < 6; ++i) press(GLFW_KEY_RIGHT_BRACKET);
    EXPECT_EQ(view.selectedJoint, kH3) << "a full turn comes back";
}

TEST_F(Keys, rightThenLeftReturnsToTheSameValue) {
    view.selectedJoint = kPsi;
    press(GLFW_KEY_RIGHT);
    EXPECT_FLOAT_EQ(value(kPsi), -50.0f + 3.0f);
    press(GLFW_KEY_LEFT);
    EXPECT_FLOAT_EQ(value(kPsi), -50.0f);
    view.selectedJoint = kH1;
    press(GLFW_KEY_LEFT);
    EXPECT_FLOAT_EQ(value(kH1), 1.0f - 0.028f);
    press(GLFW_KEY_RIGHT);
    EXPECT_FLOAT_EQ(value(kH1), 1.0f);
    EXPECT_FLOAT_EQ(value(kTheta), 30.0f) << "only the selected parameter moves";
}

TEST_F(Keys, upAndDownMoveByTenSteps) {
    press(GLFW_KEY_UP);
    EXPECT_FLOAT_EQ(value(kTheta), 30.0f + 36.0f);
    press(GLFW_KEY_DOWN);
    press(GLFW_KEY_DOWN);
    EXPECT_FLOAT_EQ(value(kTheta), 30.0f - 36.0f);
}

TEST_F(Keys, arrowKeysClampAtTheBounds) {
    for (int i = 0; i < 10; ++i) press(GLFW_KEY_UP);
    EXPECT_EQ(value(kTheta), 180.0f);
    press(GLFW_KEY_RIGHT);
    EXPECT_EQ(value(kTheta), 180.0f);
    view.selectedJoint = kH1;
    for (int i = 0; i < 10; ++i) press(GLFW_KEY_DOWN);
    EXPECT_EQ(value(kH1), 0.2f);
    press(GLFW_KEY_LEFT);
    EXPECT_EQ(value(kH1), 0.2f);
}

TEST_F(Keys, f1TogglesThePanel) {
    EXPECT_EQ(press(GLFW_KEY_F1), Request::None);
    EXPECT_FALSE(view.panelVisible);
    press(GLFW_KEY_F1);
    EXPECT_TRUE(view.panelVisible);
}

TEST_F(Keys, lTogglesTheLightMarkersWhichStartHiddenAndLeavesThePanelAlone) {
    EXPECT_FALSE(view.lightMarkers);
    EXPECT_EQ(press(GLFW_KEY_L), Request::None);
    EXPECT_TRUE(view.lightMarkers);
    EXPECT_TRUE(view.panelVisible);
    press(GLFW_KEY_L);
    EXPECT_FALSE(view.lightMarkers);
}

TEST_F(Keys, requestsLeaveTheStateAlone) {
    EXPECT_EQ(press(GLFW_KEY_R), Request::ResetCamera);
    EXPECT_EQ(press(GLFW_KEY_F), Request::FrameAll);
    EXPECT_EQ(press(GLFW_KEY_O), Request::ToggleProjection);
    EXPECT_EQ(press(GLFW_KEY_F5), Request::ReloadShaders);
    EXPECT_EQ(press(GLFW_KEY_F12), Request::Screenshot);
    EXPECT_EQ(press(GLFW_KEY_ESCAPE), Request::Quit);
    EXPECT_EQ(controls.parameterValues(), arm.parameterValues());
    EXPECT_EQ(view.shading, ShadingMode::Diffuse);
    EXPECT_TRUE(view.panelVisible);
}

TEST_F(Keys, onlyArrowsAndDrawSteppingRepeatWhenHeld) {
    for (const KeyBinding& b : keyBindings()) {
        const bool arrow = b.action == Action::JointStepUp || b.action == Action::JointStepDown ||
                           b.action == Action::JointBigStepUp || b.action == Action::JointBigStepDown;
        const bool step = b.action == Action::FewerDraws || b.action == Action::MoreDraws;
        EXPECT_EQ(b.repeats, arrow || step) << b.keys;
    }
}

TEST_F(Keys, unboundKeysHaveNoBinding) {
    EXPECT_EQ(bindingFor(GLFW_KEY_Q, false), nullptr);
    EXPECT_EQ(bindingFor(GLFW_KEY_9, false), nullptr);
}

TEST(KeysWithoutParameters, parameterKeysAreNoOps) {
    const scene::Scene empty = withoutParameters();
    viewer::Controls controls(empty);
    ViewState view;
    for (Action a : {Action::NextJoint, Action::PreviousJoint, Action::JointStepUp, Action::JointStepDown,
                     Action::JointBigStepUp, Action::JointBigStepDown})
        EXPECT_EQ(apply(a, view, controls), Request::None);
    EXPECT_EQ(view.selectedJoint, 0u);
    EXPECT_TRUE(controls.parameterValues().empty());
}

// F at the sliders' values, from an orbited and dollied-out view: the centre is the
// drawn sphere's, the direction stays, the distance is r / sin(half the narrower field)
// at the window's aspect and near/far enclose the sphere (camera_fit.h's closed forms).
TEST_F(Keys, frameAllFitsTheOrbitCameraToWhatTheSlidersDrawKeepingTheDirection) {
    viewer::OrbitCamera camera(arm.camera);
    camera.orbit(120.0f, -40.0f);
    camera.dolly(-20.0f);
    view.selectedJoint = 1;  // phi: the upper arm swings, and the bounds with it
    for (int i = 0; i < 4; ++i) press(GLFW_KEY_UP);
    const scene::BoundingSphere before = *scene::drawnBounds(arm, arm.parameterValues());
    const scene::BoundingSphere now = *scene::drawnBounds(arm, controls.parameterValues());
    ASSERT_GT(glm::distance(before.center, now.center), 0.1f);
    const glm::vec3 direction = glm::normalize(camera.camera().eye - camera.camera().center);
    for (const float aspect : {1.0f, 16.0f / 9.0f, 9.0f / 16.0f}) {
        SCOPED_TRACE(aspect);
        viewer::OrbitCamera framed = camera;
        frameAll(framed, arm, controls.parameterValues(), aspect);
        const scene::Camera c = framed.camera();
        EXPECT_EQ(c.center, now.center);
        EXPECT_LT(glm::distance(glm::normalize(c.eye - c.center), direction), 1e-5f);
        const double halfV = arm.camera.fovy * std::numbers::pi / 360.0, halfH = std::atan(aspect * std::tan(halfV));
        const double d = now.radius / std::sin(std::min(halfV, halfH));
        EXPECT_NEAR(glm::distance(c.eye, c.center), d, 1e-4 * d);
        EXPECT_NEAR(c.near, 0.99 * (d - now.radius), 1e-4 * d);
        EXPECT_NEAR(c.far, 1.01 * (d + now.radius), 1e-4 * d);
        EXPECT_EQ(c.up, arm.camera.up);
        EXPECT_EQ(c.fovy, arm.camera.fovy);
        EXPECT_FLOAT_EQ(framed.yawDegrees(), camera.yawDegrees());
        EXPECT_FLOAT_EQ(framed.pitchDegrees(), camera.pitchDegrees());
        framed.reset();  // R still goes back to the scene's camera
        EXPECT_EQ(framed.camera().eye, arm.camera.eye);
        EXPECT_EQ(framed.camera().far, arm.camera.far);
    }
}

TEST(FrameAll, aSceneThatDrawsNothingLeavesTheCameraAlone) {
    const scene::Scene empty = scenefile::parseScene(R"({ "format": "vkphong-scene/1",
        "camera": { "eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0] }, "root": {} })", "empty.json");
    viewer::OrbitCamera camera(empty.camera);
    camera.dolly(-3.0f);
    const scene::Camera before = camera.camera();
    frameAll(camera, empty, empty.parameterValues(), 1.0f);
    EXPECT_EQ(camera.camera().eye, before.eye);
    EXPECT_EQ(camera.camera().far, before.far);
}

TEST(KeepSelection, followsTheNameAcrossAReloadOrFallsBackToTheFirst) {
    viewer::Controls controls(robotArm());
    ViewState view;
    controls.adoptScene(scenefile::parseScene(R"({ "format": "vkphong-scene/1",
        "camera": { "eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0] },
        "parameters": { "d": { "value": 4 }, "psi": { "value": 0 } },
        "root": {} })", "reload.json"));
    keepSelection(view, controls, "psi");
    EXPECT_EQ(view.selectedJoint, 1u);
    keepSelection(view, controls, "h3");
    EXPECT_EQ(view.selectedJoint, 0u);
}

}  // namespace
}  // namespace vkphong::viewer

namespace vkphong::viewer {
namespace {

TEST(CameraSummary, namesTheProjectionAndTheNumberThatSizesTheView) {
    scene::Camera camera;
    camera.fovy = 40.0f;
    EXPECT_EQ(cameraSummary(camera), "perspective, fovy 40");
    camera.projection = scene::Camera::Projection::Orthographic;
    camera.height = 8.17135f;
    EXPECT_EQ(cameraSummary(camera), "orthographic, height 8.17");
}

}  // namespace
}  // namespace vkphong::viewer
