// Camera placement: --eye, --center, --up, --fovy and --ortho replace the scene camera's
// fields exactly, and what would not be a camera is refused naming the request's field.
#include "camera_placement.h"

#include "capture/errors.h"

#include <gtest/gtest.h>

#include <functional>

namespace vkphong::capture {
namespace {

std::string usageErrorOf(const std::function<void()>& body) {
    try {
        body();
    } catch (const UsageError& e) {
        return e.what();
    }
    return "no UsageError";
}

TEST(CameraPlacement, vectorsAreThreeFiniteNumbers) {
    EXPECT_EQ(parseVector(Field::Eye, "1,-2,3.5"), glm::vec3(1.0f, -2.0f, 3.5f));
    EXPECT_EQ(parseVector(Field::Eye, "+0.25,1e1,-0"), glm::vec3(0.25f, 10.0f, 0.0f));
    for (const char* text : {"1,2", "1,2,3,4", "1,,3", "a,b,c", "1,2,nan", "1,2,inf", ""})
        EXPECT_EQ(usageErrorOf([&] { parseVector(Field::Center, text); }),
                  std::string("center ").append(text).append(": expected X,Y,Z (three finite numbers)"));
}

TEST(CameraPlacement, overridesReplaceOnlyTheFieldsGiven) {
    scene::Camera camera;
    camera.near = 0.5f;
    RenderOptions options;
    options.eye = "1,2,3";
    options.fovy = 60.0f;
    applyCameraOptions(options, camera);
    EXPECT_EQ(camera.eye, glm::vec3(1.0f, 2.0f, 3.0f));
    EXPECT_EQ(camera.center, glm::vec3(0.0f));
    EXPECT_EQ(camera.up, glm::vec3(0.0f, 1.0f, 0.0f));
    EXPECT_EQ(camera.fovy, 60.0f);
    EXPECT_EQ(camera.near, 0.5f);
    EXPECT_EQ(camera.projection, scene::Camera::Projection::Perspective);

    options = {};
    options.center = "0,0,-1";
    options.up = "1,0,0";
    options.ortho = 4.0f;
    applyCameraOptions(options, camera);
    EXPECT_EQ(camera.eye, glm::vec3(1.0f, 2.0f, 3.0f));
    EXPECT_EQ(camera.center, glm::vec3(0.0f, 0.0f, -1.0f));
    EXPECT_EQ(camera.up, glm::vec3(1.0f, 0.0f, 0.0f));
    EXPECT_EQ(camera.projection, scene::Camera::Projection::Orthographic);
    EXPECT_EQ(camera.height, 4.0f);
    EXPECT_EQ(camera.fovy, 60.0f);  // kept, unused
}

TEST(CameraPlacement, whatIsNotACameraIsRefused) {
    const auto errorOf = [](const std::function<void(RenderOptions&)>& set, scene::Camera camera = {}) {
        RenderOptions options;
        set(options);
        return usageErrorOf([&] { applyCameraOptions(options, camera); });
    };
    EXPECT_EQ(errorOf([](RenderOptions& o) { o.eye = "0,0,0"; }), "eye/center: the eye must differ from the centre");
    EXPECT_EQ(errorOf([](RenderOptions& o) { o.up = "0,0,2"; }),  // parallel to the view (eye at +z)
              "up: must be non-zero and not parallel to the view direction");
    EXPECT_EQ(errorOf([](RenderOptions& o) { o.up = "0,0,0"; }),
              "up: must be non-zero and not parallel to the view direction");
    EXPECT_EQ(errorOf([](RenderOptions& o) { o.fovy = 180.0f; }), "fovy: must be in (0, 180) degrees");
    EXPECT_EQ(errorOf([](RenderOptions& o) { o.fovy = 0.0f; }), "fovy: must be in (0, 180) degrees");
    EXPECT_EQ(errorOf([](RenderOptions& o) {
                  o.fovy = 30.0f;
                  o.ortho = 2.0f;
              }),
              "fovy and ortho: an orthographic view has no field of view (ortho gives its height)");
    EXPECT_EQ(errorOf([](RenderOptions& o) { o.ortho = 0.0f; }),
              "ortho: the height must be a finite number greater than 0");
    scene::Camera orthographic;
    orthographic.projection = scene::Camera::Projection::Orthographic;
    EXPECT_EQ(errorOf([](RenderOptions& o) { o.fovy = 30.0f; }, orthographic),
              "fovy: the scene's camera is orthographic (sized by its height, which ortho replaces)");
}

// A scene with nothing drawn: the overrides apply, and there is nothing to frame for --fit.
TEST(CameraPlacement, placeCameraAppliesTheOverridesToThePosesCamera) {
    scene::Scene scene;
    scene.camera.eye = {0.0f, 0.0f, 9.0f};
    scene.camera.far = 50.0f;
    RenderOptions options;
    options.scene = "scene.json";
    options.eye = "0,3,4";
    options.fit = true;
    scene::Pose pose = scene::filePose(scene);
    placeCamera(options, scene, pose);
    EXPECT_EQ(pose.camera.eye, glm::vec3(0.0f, 3.0f, 4.0f));
    EXPECT_EQ(pose.camera.center, glm::vec3(0.0f));
    EXPECT_EQ(pose.camera.far, 50.0f);
}

}  // namespace
}  // namespace vkphong::capture
