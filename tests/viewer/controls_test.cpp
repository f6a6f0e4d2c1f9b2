// The scene's parameters as the viewer edits them: the calls the sliders and keys make,
// so clamping, step sizes and reloads are proven without a window (the key bindings:
// tests/viewer/view_state_test.cpp).
#include "viewer/controls.h"
#include "scenefile/loader.h"

#include "test_util.h"

#include <cmath>
#include <filesystem>
#include <string>

namespace vkphong::viewer {
namespace {

scene::Scene robotArm() { return scenefile::loadScene(std::filesystem::path(VKPHONG_ASSETS_DIR) / "scenes/robot_arm.json"); }

// A scene with just these parameters (a JSON object body) and one box.
scene::Scene withParameters(const std::string& parameters) {
    return scenefile::parseScene(R"({ "format": "vkphong-scene/1",
        "camera": { "eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0] },
        "parameters": {)" + parameters + R"(},
        "materials": { "grey": { "kd": [0.5, 0.5, 0.5] } },
        "root": { "geometry": [ { "mesh": "box", "material": "grey" } ] } })",
                      "controls_test.json");
}

// Robot arm parameter order: theta, phi, psi, h1, h2, h3.
constexpr std::size_t kTheta = 0, kPsi = 2, kH1 = 3;

TEST(Controls, startWithTheSceneValues) {
    const scene::Scene scene = robotArm();
    const Controls controls(scene);
    EXPECT_EQ(controls.parameterValues(), scene.parameterValues());
    ASSERT_EQ(controls.parameters().size(), 6u);
    EXPECT_EQ(controls.parameters()[kTheta].name, "theta");
}

TEST(Controls, setParameterClampsToMinAndMax) {
    Controls controls(robotArm());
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
    Controls controls(withParameters(R"("free": { "value": 1 }, "floor": { "value": 0, "min": 0 })"));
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
    const scene::Scene scene = robotArm();
    Controls controls(scene);
    controls.setParameter(6, 1.0f);
    controls.setParameter(kTheta, std::nanf(""));
    controls.setParameter(kPsi, INFINITY);
    EXPECT_EQ(controls.parameterValues(), scene.parameterValues());
    EXPECT_EQ(controls.step(6), 0.0f);
}

TEST(Controls, stepIsAHundredthOfTheRangeOrOneForAnglesOrATenth) {
    const Controls arm(robotArm());
    EXPECT_FLOAT_EQ(arm.step(kTheta), 3.6f);
    EXPECT_FLOAT_EQ(arm.step(kH1), 0.028f);
    const Controls free(
        withParameters(R"("angle": { "value": -45 }, "length": { "value": 2.5 }, "half": { "value": 30, "max": 90 })"));
    EXPECT_EQ(free.step(0), 1.0f);
    EXPECT_EQ(free.step(1), 0.1f);
    EXPECT_EQ(free.step(2), 1.0f) << "one bound is not a range";
}

TEST(Controls, adoptSceneKeepsValuesByNameClampedAndTakesNewOnes) {
    Controls controls(withParameters(R"("a": { "value": 1 }, "b": { "value": 2 }, "c": { "value": 3 })"));
    controls.setParameter(0, 50.0f);
    controls.setParameter(1, -7.0f);
    controls.setParameter(2, 9.0f);
    // "b" is gone, "a" gets a range that excludes 50, "c" moves, "d" is new.
    controls.adoptScene(withParameters(R"("d": { "value": 4 }, "c": { "value": 0 }, "a": { "value": 1, "min": 0, "max": 10 })"));
    ASSERT_EQ(controls.parameters().size(), 3u);
    EXPECT_EQ(controls.parameters()[0].name, "d");
    EXPECT_EQ(controls.parameterValues(), (std::vector<float>{4.0f, 9.0f, 10.0f}));
    EXPECT_EQ(controls.step(2), 0.1f) << "steps come from the new scene's ranges";
}

TEST(Controls, withoutParametersEverythingIsANoOp) {
    Controls controls(withParameters(""));
    controls.setParameter(0, 1.0f);
    EXPECT_TRUE(controls.parameterValues().empty());
    EXPECT_EQ(controls.step(0), 0.0f);
    controls.adoptScene(robotArm());
    EXPECT_EQ(controls.parameterValues(), robotArm().parameterValues());
}

}  // namespace
}  // namespace vkphong::viewer
