// The viewer's controls on synthetic key presses: the same calls the sliders make, so
// clamping, step sizes, selection wrapping and key bindings are proven without a window.
#include "scene/controls.h"
#include "scene/loader.h"

#include "test_util.h"

#include <cmath>
#include <filesystem>
#include <string>

namespace vkphong::scene {
namespace {

constexpr std::uint32_t kModes = 3;  // emissive, ambient, diffuse

Scene robotArm() { return loadScene(std::filesystem::path(VKPHONG_ASSETS_DIR) / "scenes/robot_arm.json"); }

// A scene with just these parameters (a JSON object body) and one box.
Scene withParameters(const std::string& parameters) {
    return parseScene(R"({ "format": "vkphong-scene/1",
        "camera": { "eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0] },
        "parameters": {)" + parameters + R"(},
        "materials": { "grey": { "kd": [0.5, 0.5, 0.5] } },
        "root": { "geometry": [ { "mesh": "box", "material": "grey" } ] } })",
                      "controls_test.json");
}

// Robot arm parameter order: theta, phi, psi, h1, h2, h3.
constexpr std::size_t kTheta = 0, kPsi = 2, kH1 = 3, kH3 = 5;

TEST(Controls, startWithTheSceneValuesFirstParameterAndPanelShown) {
    const Scene scene = robotArm();
    const Controls controls(scene, kModes, 2);
    EXPECT_EQ(controls.parameterValues(), scene.parameterValues());
    ASSERT_EQ(controls.parameters().size(), 6u);
    EXPECT_EQ(controls.parameters()[kTheta].name, "theta");
    EXPECT_EQ(controls.selectedParameter(), 0u);
    EXPECT_EQ(controls.shading(), 2u);
    EXPECT_TRUE(controls.panelVisible());
}

TEST(Controls, anInitialShadingBeyondTheModesPicksTheLast) {
    EXPECT_EQ(Controls(robotArm(), kModes, 7).shading(), 2u);
}

TEST(Controls, setParameterClampsToMinAndMax) {
    Controls controls(robotArm(), kModes, 2);
    controls.setParameter(kTheta, 500.0f);
    EXPECT_EQ(controls.parameterValues()[kTheta], 180.0f);
    controls.setParameter(kTheta, -500.0f);
    EXPECT_EQ(controls.parameterValues()[kTheta], -180.0f);
    controls.setParameter(kH1, 0.0f);
    EXPECT_EQ(controls.parameterValues()[kH1], 0.2f);
    controls.setParameter(kH1, 2.5f);
    EXPECT_EQ(controls.parameterValues()[kH1], 2.5f);
}

TEST(Controls, unboundedParametersAreNotClamped) {
    Controls controls(withParameters(R"("free": { "value": 1 }, "floor": { "value": 0, "min": 0 })"), kModes, 2);
    controls.setParameter(0, 1e6f);
    EXPECT_EQ(controls.parameterValues()[0], 1e6f);
    controls.setParameter(0, -1e6f);
    EXPECT_EQ(controls.parameterValues()[0], -1e6f);
    controls.setParameter(1, 1e6f);
    EXPECT_EQ(controls.parameterValues()[1], 1e6f);
    controls.setParameter(1, -1.0f);
    EXPECT_EQ(controls.parameterValues()[1], 0.0f);
}

TEST(Controls, outOfRangeIndexAndNonFiniteValuesAreIgnored) {
    const Scene scene = robotArm();
    Controls controls(scene, kModes, 2);
    controls.setParameter(6, 1.0f);
    controls.setParameter(kTheta, std::nanf(""));
    controls.setParameter(kPsi, INFINITY);
    EXPECT_EQ(controls.parameterValues(), scene.parameterValues());
    controls.selectParameter(6);
    EXPECT_EQ(controls.selectedParameter(), 0u);
    EXPECT_EQ(controls.step(6), 0.0f);
}

TEST(Controls, stepIsAHundredthOfTheRangeOrOneForAnglesOrATenth) {
    const Controls arm(robotArm(), kModes, 2);
    EXPECT_FLOAT_EQ(arm.step(kTheta), 3.6f);
    EXPECT_FLOAT_EQ(arm.step(kH1), 0.028f);
    const Controls free(
        withParameters(R"("angle": { "value": -45 }, "length": { "value": 2.5 }, "half": { "value": 30, "max": 90 })"),
        kModes, 2);
    EXPECT_EQ(free.step(0), 1.0f);
    EXPECT_EQ(free.step(1), 0.1f);
    EXPECT_EQ(free.step(2), 1.0f) << "one bound is not a range";
}

TEST(Controls, digitKeysPickTheShadingModesThatExist) {
    Controls controls(robotArm(), kModes, 2);
    EXPECT_EQ(controls.handleKey(Key::Digit0), KeyAction::None);
    EXPECT_EQ(controls.shading(), 0u);
    controls.handleKey(Key::Digit1);
    EXPECT_EQ(controls.shading(), 1u);
    controls.handleKey(Key::Digit2);
    EXPECT_EQ(controls.shading(), 2u);
    controls.handleKey(Key::Digit3);
    EXPECT_EQ(controls.shading(), 2u) << "mode 3 does not exist yet";
    controls.setShading(3);
    EXPECT_EQ(controls.shading(), 2u);

    Controls four(robotArm(), 4, 0);
    four.handleKey(Key::Digit3);
    EXPECT_EQ(four.shading(), 3u);
}

TEST(Controls, tabAndBracketsSelectTheNextAndPreviousParameterWrapping) {
    Controls controls(robotArm(), kModes, 2);
    controls.handleKey(Key::ShiftTab);
    EXPECT_EQ(controls.selectedParameter(), kH3) << "previous of the first is the last";
    controls.handleKey(Key::Tab);
    EXPECT_EQ(controls.selectedParameter(), 0u) << "next of the last is the first";
    controls.handleKey(Key::RightBracket);
    controls.handleKey(Key::Tab);
    EXPECT_EQ(controls.selectedParameter(), 2u);
    controls.handleKey(Key::LeftBracket);
    EXPECT_EQ(controls.selectedParameter(), 1u);
    controls.handleKey(Key::LeftBracket);
    controls.handleKey(Key::LeftBracket);
    EXPECT_EQ(controls.selectedParameter(), kH3);
    for (int i = 0; i < 6; ++i) controls.handleKey(Key::RightBracket);
    EXPECT_EQ(controls.selectedParameter(), kH3) << "a full turn comes back";
}

TEST(Controls, rightThenLeftReturnsToTheSameValue) {
    Controls controls(robotArm(), kModes, 2);
    controls.selectParameter(kPsi);
    controls.handleKey(Key::Right);
    EXPECT_FLOAT_EQ(controls.parameterValues()[kPsi], -50.0f + 3.0f);
    controls.handleKey(Key::Left);
    EXPECT_FLOAT_EQ(controls.parameterValues()[kPsi], -50.0f);
    controls.selectParameter(kH1);
    controls.handleKey(Key::Left);
    EXPECT_FLOAT_EQ(controls.parameterValues()[kH1], 1.0f - 0.028f);
    controls.handleKey(Key::Right);
    EXPECT_FLOAT_EQ(controls.parameterValues()[kH1], 1.0f);
    EXPECT_FLOAT_EQ(controls.parameterValues()[kTheta], 30.0f) << "only the selected parameter moves";
}

TEST(Controls, upAndDownMoveByTenSteps) {
    Controls controls(robotArm(), kModes, 2);
    controls.handleKey(Key::Up);
    EXPECT_FLOAT_EQ(controls.parameterValues()[kTheta], 30.0f + 36.0f);
    controls.handleKey(Key::Down);
    controls.handleKey(Key::Down);
    EXPECT_FLOAT_EQ(controls.parameterValues()[kTheta], 30.0f - 36.0f);
}

TEST(Controls, arrowKeysClampAtTheBounds) {
    Controls controls(robotArm(), kModes, 2);
    for (int i = 0; i < 10; ++i) controls.handleKey(Key::Up);
    EXPECT_EQ(controls.parameterValues()[kTheta], 180.0f);
    controls.handleKey(Key::Right);
    EXPECT_EQ(controls.parameterValues()[kTheta], 180.0f);
    controls.selectParameter(kH1);
    for (int i = 0; i < 10; ++i) controls.handleKey(Key::Down);
    EXPECT_EQ(controls.parameterValues()[kH1], 0.2f);
    controls.handleKey(Key::Left);
    EXPECT_EQ(controls.parameterValues()[kH1], 0.2f);
}

TEST(Controls, f1TogglesThePanel) {
    Controls controls(robotArm(), kModes, 2);
    EXPECT_EQ(controls.handleKey(Key::F1), KeyAction::None);
    EXPECT_FALSE(controls.panelVisible());
    controls.handleKey(Key::F1);
    EXPECT_TRUE(controls.panelVisible());
    controls.setPanelVisible(false);
    EXPECT_FALSE(controls.panelVisible());
}

TEST(Controls, f12AsksForAScreenshot) {
    const Scene scene = robotArm();
    Controls controls(scene, kModes, 2);
    EXPECT_EQ(controls.handleKey(Key::F12), KeyAction::Screenshot);
    EXPECT_EQ(controls.parameterValues(), scene.parameterValues());
    EXPECT_EQ(controls.shading(), 2u);
}

TEST(Controls, rAsksForACameraResetAndF5ForAShaderReload) {
    const Scene scene = robotArm();
    Controls controls(scene, kModes, 2);
    EXPECT_EQ(controls.handleKey(Key::R), KeyAction::ResetCamera);
    EXPECT_EQ(controls.handleKey(Key::F5), KeyAction::ReloadShaders);
    EXPECT_EQ(controls.parameterValues(), scene.parameterValues());
    EXPECT_EQ(controls.shading(), 2u);
    EXPECT_TRUE(controls.panelVisible());
}

TEST(Controls, adoptSceneKeepsValuesByNameClampedAndTakesNewOnes) {
    Controls controls(withParameters(R"("a": { "value": 1 }, "b": { "value": 2 }, "c": { "value": 3 })"), kModes, 2);
    controls.setParameter(0, 50.0f);
    controls.setParameter(1, -7.0f);
    controls.setParameter(2, 9.0f);
    controls.selectParameter(2);
    // "b" is gone, "a" gets a range that excludes 50, "c" moves, "d" is new.
    controls.adoptScene(withParameters(R"("d": { "value": 4 }, "c": { "value": 0 }, "a": { "value": 1, "min": 0, "max": 10 })"));
    ASSERT_EQ(controls.parameters().size(), 3u);
    EXPECT_EQ(controls.parameters()[0].name, "d");
    EXPECT_EQ(controls.parameterValues(), (std::vector<float>{4.0f, 9.0f, 10.0f}));
    EXPECT_EQ(controls.selectedParameter(), 1u) << "the selection follows \"c\"";
    EXPECT_EQ(controls.step(2), 0.1f) << "steps come from the new scene's ranges";
}

TEST(Controls, adoptSceneSelectsTheFirstParameterWhenTheSelectedOneIsGone) {
    Controls controls(robotArm(), kModes, 2);
    controls.selectParameter(kH3);
    controls.adoptScene(withParameters(R"("theta": { "value": 0 }, "other": { "value": 1 })"));
    EXPECT_EQ(controls.selectedParameter(), 0u);
    EXPECT_EQ(controls.parameterValues(), (std::vector<float>{30.0f, 1.0f}));
}

TEST(Controls, parameterKeysAreNoOpsWithoutParameters) {
    Controls controls(withParameters(""), kModes, 2);
    for (const Key key : {Key::Tab, Key::ShiftTab, Key::LeftBracket, Key::RightBracket, Key::Left, Key::Right,
                          Key::Up, Key::Down}) {
        EXPECT_EQ(controls.handleKey(key), KeyAction::None);
    }
    controls.setParameter(0, 1.0f);
    controls.selectParameter(0);
    EXPECT_TRUE(controls.parameterValues().empty());
    EXPECT_EQ(controls.selectedParameter(), 0u);
    EXPECT_EQ(controls.step(0), 0.0f);
    controls.adoptScene(robotArm());
    EXPECT_EQ(controls.parameterValues(), robotArm().parameterValues());
}

}  // namespace
}  // namespace vkphong::scene
