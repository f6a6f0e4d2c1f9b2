// The Pose, the per-frame state a loaded Scene is drawn at: it starts from the file's
// values and camera, animation moves it and never the scene, and one clamp
// (Parameter::clamped) serves --set, the tracks and the viewer's sliders.
#include "scene/pose.h"
#include "scenefile/loader.h"
#include "viewer/controls.h"

#include "scene_json.h"

#include <gtest/gtest.h>

namespace vkphong::scene {
namespace {

Parameter ranged(std::optional<float> min, std::optional<float> max) { return {"p", 0.0f, min, max}; }

TEST(OneClamp, clampsToEachBoundItHas) {
    EXPECT_EQ(ranged(-90.0f, 90.0f).clamped(120.0f), 90.0f);
    EXPECT_EQ(ranged(-90.0f, 90.0f).clamped(-120.0f), -90.0f);
    EXPECT_EQ(ranged(-90.0f, 90.0f).clamped(45.0f), 45.0f);
    EXPECT_EQ(ranged(std::nullopt, 2.0f).clamped(-1e30f), -1e30f);
    EXPECT_EQ(ranged(0.0f, std::nullopt).clamped(1e30f), 1e30f);
    EXPECT_EQ(ranged(std::nullopt, std::nullopt).clamped(-7.0f), -7.0f);
}

// --set (the loader) and the sliders (Controls) give what Parameter::clamped gives.
TEST(OneClamp, setParameterAndTheSlidersAgreeWithIt) {
    Scene s = scenefile::parseScene(test::withRoot("{}"), "x.json");  // theta: min -90, max 90
    viewer::Controls controls(s);
    for (const float value : {-1000.0f, -90.0f, 12.5f, 90.0f, 1000.0f}) {
        const float expected = s.parameters[1].clamped(value);
        controls.setParameter(1, value);
        EXPECT_EQ(controls.parameterValues()[1], expected) << value;
        (void)scenefile::setParameter(s, "theta", value);
        EXPECT_EQ(s.parameters[1].value, expected) << value;
    }
}

TEST(Pose, theFilesPoseIsItsValuesAndCamera) {
    const Scene s = scenefile::parseScene(test::withRoot("{}"), "x.json");
    const Pose pose = filePose(s);
    EXPECT_EQ(pose.parameters, (std::vector<float>{1.0f, 30.0f}));
    EXPECT_EQ(pose.time, 0.0f);
    EXPECT_EQ(pose.camera.eye, s.camera.eye);
    EXPECT_EQ(pose.camera.center, s.camera.center);
}

TEST(Pose, animationMovesThePoseNotTheScene) {
    const Scene s = scenefile::parseScene(
        test::withRoot("{}", R"("animation": {"duration": 4, "tracks": {"theta": {"keys": [[0, -30], [2, 150]]}}},)"),
        "x.json");
    Pose pose = filePose(s);
    pose.parameters[0] = 7.0f;  // untracked: kept
    applyAnimation(s, 1.0f, pose);
    EXPECT_EQ(pose.time, 1.0f);
    EXPECT_FLOAT_EQ(pose.parameters[1], 60.0f);
    EXPECT_EQ(pose.parameters[0], 7.0f);
    applyAnimation(s, 2.0f, pose);
    EXPECT_FLOAT_EQ(pose.parameters[1], 90.0f);  // 150 clamped to max
    EXPECT_EQ(s.parameterValues(), (std::vector<float>{1.0f, 30.0f})) << "the scene keeps the file's values";
}

TEST(Pose, posedParametersAreTheScenesWithThePosesValues) {
    const Scene s = scenefile::parseScene(test::withRoot("{}"), "x.json");
    Pose pose = filePose(s);
    pose.parameters = {2.0f, -45.0f};
    const std::vector<Parameter> posed = posedParameters(s, pose);
    ASSERT_EQ(posed.size(), 2u);
    EXPECT_EQ(posed[1].name, "theta");
    EXPECT_EQ(posed[1].value, -45.0f);
    EXPECT_EQ(posed[1].max, 90.0f);
    EXPECT_EQ(posed[0].value, 2.0f);
    EXPECT_EQ(s.parameters[1].value, 30.0f);
}

// The viewer starts from the command's pose (--set), not the file's.
TEST(Pose, controlsStartFromTheGivenPose) {
    const Scene s = scenefile::parseScene(test::withRoot("{}"), "x.json");
    Pose pose = filePose(s);
    pose.parameters = {4.0f, 60.0f};
    const viewer::Controls controls(s, pose);
    EXPECT_EQ(controls.parameterValues(), pose.parameters);
}

}  // namespace
}  // namespace vkphong::scene
