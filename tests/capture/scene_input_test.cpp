// Scene input: a command's overrides (--time, --set, a batch frame's values, the camera
// options) go into a Pose, and the loaded Scene stays as the file says, so a batch
// draws every frame from the same scene without restoring it.
#include "capture/scene_input.h"

#include "scenefile/loader.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace vkphong::capture {
namespace {

// theta has min -90, max 90 and a track; h1 has neither.
scene::Scene animatedScene() {
    return scenefile::parseScene(R"({"format": "vkphong-scene/1",
      "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]},
      "parameters": {"h1": {"value": 1}, "theta": {"value": 30, "min": -90, "max": 90}},
      "materials": {"red": {"kd": [1, 0, 0]}},
      "animation": {"duration": 4, "tracks": {"theta": {"keys": [[0, 0], [4, 80]]}}},
      "root": {"geometry": [{"mesh": "box", "material": "red"}]}})",
                             "scene.json");
}

RenderOptions frameOptions() {
    RenderOptions options;
    options.scene = "scene.json";
    options.assignments = {"h1=2.5"};
    options.eye = "0,3,4";
    return options;
}

TEST(SceneInput, aFramesPoseLeavesTheSceneAsLoaded) {
    const scene::Scene scene = animatedScene();
    const std::vector<std::pair<std::string, float>> values{{"theta", 500.0f}};
    scene::Pose pose;
    const std::vector<std::string> notes = applyOverrides(frameOptions(), scene, 2.0f, values, pose);
    EXPECT_EQ(pose.parameters, (std::vector<float>{2.5f, 90.0f}));  // --set, then the frame's value clamped
    EXPECT_EQ(pose.time, 2.0f);
    EXPECT_EQ(pose.camera.eye, glm::vec3(0.0f, 3.0f, 4.0f));
    EXPECT_EQ(notes, (std::vector<std::string>{"theta: clamped to max 90"}));
    EXPECT_EQ(scene.parameterValues(), (std::vector<float>{1.0f, 30.0f})) << "the file's values";
    EXPECT_EQ(scene.camera.eye, glm::vec3(0.0f, 0.0f, 5.0f)) << "the file's camera";
}

// Each frame starts from the file's pose: nothing carries over from the frame before.
TEST(SceneInput, eachFrameStartsFromTheFilesPose) {
    const scene::Scene scene = animatedScene();
    RenderOptions options;
    options.scene = "scene.json";
    scene::Pose pose;
    const std::vector<std::pair<std::string, float>> first{{"h1", 7.0f}};
    (void)applyOverrides(options, scene, 1.0f, first, pose);
    EXPECT_EQ(pose.parameters, (std::vector<float>{7.0f, 20.0f}));
    (void)applyOverrides(options, scene, 3.0f, {}, pose);
    EXPECT_EQ(pose.parameters, (std::vector<float>{1.0f, 60.0f}));
    EXPECT_EQ(pose.camera.eye, scene.camera.eye);
}

}  // namespace
}  // namespace vkphong::capture
