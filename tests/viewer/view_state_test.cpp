// The viewer's keys on synthetic presses, through the real key table and apply(): the
// same clamped calls the sliders make, selection wrapping, the shading modes, and the
// requests the frame loop acts on. No window.
#include "viewer/key_bindings.h"
#include "viewer/view_state.h"

#include "scene/loader.h"

#include <GLFW/glfw3.h>

#include <filesystem>
#include <gtest/gtest.h>

namespace vkphong::viewer {
namespace {

using render::ShadingMode;

scene::Scene robotArm() { return scene::loadScene(std::filesystem::path(VKPHONG_SCENES) / "robot_arm.json"); }

scene::Scene withoutParameters() {
    return scene::parseScene(R"({ "format": "vkphong-scene/1",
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
    scene::Controls controls{arm};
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

TEST_F(Keys, requestsLeaveTheStateAlone) {
    EXPECT_EQ(press(GLFW_KEY_R), Request::ResetCamera);
    EXPECT_EQ(press(GLFW_KEY_F5), Request::ReloadShaders);
    EXPECT_EQ(press(GLFW_KEY_F12), Request::Screenshot);
    EXPECT_EQ(press(GLFW_KEY_ESCAPE), Request::Quit);
    EXPECT_EQ(controls.parameterValues(), arm.parameterValues());
    EXPECT_EQ(view.shading, ShadingMode::Diffuse);
    EXPECT_TRUE(view.panelVisible);
}

TEST_F(Keys, onlyArrowsRepeatWhenHeld) {
    for (const KeyBinding& b : keyBindings()) {
        const bool arrow = b.action == Action::JointStepUp || b.action == Action::JointStepDown ||
                           b.action == Action::JointBigStepUp || b.action == Action::JointBigStepDown;
        EXPECT_EQ(b.repeats, arrow) << b.keys;
    }
}

TEST_F(Keys, unboundKeysHaveNoBinding) {
    EXPECT_EQ(bindingFor(GLFW_KEY_Q, false), nullptr);
    EXPECT_EQ(bindingFor(GLFW_KEY_9, false), nullptr);
}

TEST(KeysWithoutParameters, parameterKeysAreNoOps) {
    const scene::Scene empty = withoutParameters();
    scene::Controls controls(empty);
    ViewState view;
    for (Action a : {Action::NextJoint, Action::PreviousJoint, Action::JointStepUp, Action::JointStepDown,
                     Action::JointBigStepUp, Action::JointBigStepDown})
        EXPECT_EQ(apply(a, view, controls), Request::None);
    EXPECT_EQ(view.selectedJoint, 0u);
    EXPECT_TRUE(controls.parameterValues().empty());
}

TEST(KeepSelection, followsTheNameAcrossAReloadOrFallsBackToTheFirst) {
    scene::Controls controls(robotArm());
    ViewState view;
    controls.adoptScene(scene::parseScene(R"({ "format": "vkphong-scene/1",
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
