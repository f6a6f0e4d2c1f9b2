// prepareFrame, the one step "traverse, then lights, then makeFrameUniforms" capture,
// batch and viewer share: it equals those steps taken one by one at the pose's
// parameters and camera, never the scene's. No device needed.
#include "render/frame.h"

#include "scenefile/loader.h"
#include "scene/traverse.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

namespace vkphong {
namespace {

// A lamp on the arm: a node light placed by the parameters.
scene::Scene lampArm() {
    return scenefile::loadScene(std::filesystem::path(VKPHONG_SCENES) / "robot_arm_lamp.json");
}

bool sameBytes(const auto& a, const auto& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(PrepareFrame, equalsTraverseThenLightsThenUniformsAtThePose) {
    const scene::Scene scene = lampArm();
    scene::Pose pose = scene::filePose(scene);
    pose.parameters[0] += 40.0f;  // theta: the lamp moves
    pose.camera.eye = {2.0f, 7.0f, 3.0f};
    const render::ShadingOptions shading{render::ShadingMode::Phong};
    const render::PreparedFrame frame = render::prepareFrame(scene, pose, 1.5f, shading);

    scene::MatrixStack stack;
    const scene::DrawList draws = scene::traverse(scene, pose.parameters, stack);
    const std::vector<scene::Light> lights = scene::worldLights(scene, pose.parameters);
    const shader::FrameUniforms uniforms = render::makeFrameUniforms(scene, pose.camera, 1.5f, shading, lights);

    ASSERT_EQ(frame.draws.size(), draws.size());
    for (std::size_t i = 0; i < draws.size(); ++i) {
        EXPECT_EQ(frame.draws[i].model, draws[i].model) << i;
        EXPECT_EQ(frame.draws[i].mesh, draws[i].mesh) << i;
        EXPECT_EQ(frame.draws[i].mirrored, draws[i].mirrored) << i;
    }
    ASSERT_EQ(frame.lights.size(), 2u);  // the scene's, then the lamp
    for (std::size_t i = 0; i < lights.size(); ++i) EXPECT_TRUE(sameBytes(frame.lights[i], lights[i])) << i;
    EXPECT_TRUE(sameBytes(frame.uniforms, uniforms));
}

// The pose, not the scene: the file's pose draws elsewhere than a moved one.
TEST(PrepareFrame, drawsThePoseNotTheScenesValues) {
    const scene::Scene scene = lampArm();
    scene::Pose pose = scene::filePose(scene);
    const render::PreparedFrame atFile = render::prepareFrame(scene, pose, 1.0f, {});
    pose.parameters[0] += 40.0f;
    pose.camera.eye.x += 1.0f;
    const render::PreparedFrame moved = render::prepareFrame(scene, pose, 1.0f, {});
    EXPECT_NE(atFile.draws.back().model, moved.draws.back().model);
    EXPECT_NE(atFile.lights.back().position, moved.lights.back().position);
    EXPECT_NE(atFile.uniforms.view, moved.uniforms.view);
}

}  // namespace
}  // namespace vkphong
