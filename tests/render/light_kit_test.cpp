// The camera light kit of a model file seen alone (docs/scene_format.md, "Model files as
// scenes"; issue 20 problem 8): key, fill and head light given in eye space and placed
// from each frame's view, so whatever side the camera (or the viewer's orbit) looks at is
// lit; a scene file's lights stay where the file puts them in world space.
#include "gpu_environment.h"

#include "render/frame.h"
#include "scene/pose.h"
#include "scenefile/model_scene.h"

#include <glm/gtc/constants.hpp>

#include <cmath>

namespace vkphong::test {
namespace {

std::filesystem::path data(const std::string& name) { return std::filesystem::path(VKPHONG_TEST_DATA_DIR) / name; }

// The pose of `s` with the eye at `eye`, looking at its camera's centre.
scene::Pose seenFrom(const scene::Scene& s, glm::vec3 eye) {
    scene::Pose pose = scene::filePose(s);
    pose.camera.eye = eye;
    return pose;
}

TEST(LightKit, theHeadLightPointsAtTheEyeFromEveryOrbitPosition) {
    const scene::Scene s = scenefile::sceneForModel(data("obj/cube_assimp.obj"));
    ASSERT_EQ(s.lights.size(), 3u);
    const glm::vec3 centre = s.camera.center;
    for (float degrees = 0.0f; degrees < 360.0f; degrees += 45.0f) {
        const float a = glm::radians(degrees);
        const glm::vec3 eye = centre + 4.0f * glm::vec3(std::sin(a), 0.5f, std::cos(a));
        const render::PreparedFrame frame = render::prepareFrame(s, seenFrom(s, eye), 1.0f, {});
        const glm::vec3 head = frame.lights.at(2).toLight, towardsEye = glm::normalize(eye - centre);
        EXPECT_NEAR(glm::dot(head, towardsEye), 1.0f, 1e-5f) << degrees << " degrees";
        EXPECT_NEAR(frame.uniforms.lights[2].toLight.z, head.z, 1e-6f);  // what the shaders get
    }
}

TEST(LightKit, aWhiteFaceOnSurfaceStaysAtOrBelowOne) {
    const scene::Scene s = scenefile::sceneForModel(data("obj/cube_assimp.obj"));
    float faceOn = s.ambient.r;  // N = the eye-space +z
    for (const scene::Light& l : s.lights) faceOn += l.intensity.r * std::max(0.0f, l.toLight.z);
    EXPECT_LE(faceOn, 1.0f);
    EXPECT_NEAR(faceOn, 0.894f, 0.001f);  // docs/scene_format.md's figure
}

TEST(LightKit, aSceneFilesLightsStayFixedInWorldSpace) {
    scene::Scene s = scenefile::sceneForModel(data("obj/cube_assimp.obj"));
    for (scene::Light& l : s.lights) l.followsCamera = false;  // as a scene file's are
    const render::PreparedFrame a = render::prepareFrame(s, seenFrom(s, {4, 0, 0}), 1.0f, {});
    const render::PreparedFrame b = render::prepareFrame(s, seenFrom(s, {0, 0, 4}), 1.0f, {});
    for (std::size_t i = 0; i < s.lights.size(); ++i) EXPECT_EQ(a.lights[i].toLight, b.lights[i].toLight);
}

class LightKitRender : public ValidatedTest {};

// regr_3429812.obj is one quad with Ka 0 facing away from both of the old world-fixed
// default lights: it drew black on black.
TEST_F(LightKitRender, theQuadOfRegr3429812IsLit) {
    const std::filesystem::path model = "/usr/share/assimp/models/OBJ/regr_3429812.obj";
    if (!std::filesystem::exists(model)) GTEST_SKIP() << model << " is absent (Debian's assimp-testmodels)";
    const scene::Scene s = scenefile::sceneForModel(model);
    const Pixels p = renderScene(s, {.width = 128, .height = 128});
    std::size_t lit = 0;
    for (uint32_t y = 0; y < p.height; ++y)
        for (uint32_t x = 0; x < p.width; ++x) lit += glm::all(glm::greaterThan(p.at(x, y), glm::ivec3(40)));
    EXPECT_GT(lit, 20u) << "pixels brighter than 40/255";
}

// The viewer's orbit moves the pose's camera: the face the eye looks at is lit from
// every side (the old key and fill lit a face turned from both by ambient alone).
TEST_F(LightKitRender, orbitingKeepsTheFaceTowardsTheCameraLit) {
    const scene::Scene s = scenefile::sceneForModel(data("obj/cube_assimp.obj"));
    const glm::vec3 centre = s.camera.center;
    const float distance = glm::length(s.camera.eye - centre);
    for (float degrees = 0.0f; degrees < 360.0f; degrees += 90.0f) {
        const float a = glm::radians(degrees);
        const scene::Pose pose = seenFrom(s, centre + distance * glm::vec3(std::sin(a), 0.0f, std::cos(a)));
        scene::Scene posed = s;
        posed.camera = pose.camera;
        const Pixels p = renderScene(posed, {.width = 32, .height = 32});
        // The face seen head-on: kd 0.6 (cube_assimp.mtl) times 0.894, in sRGB about 200.
        EXPECT_GT(p.center().g, 150) << degrees << " degrees";
    }
}

}  // namespace
}  // namespace vkphong::test
