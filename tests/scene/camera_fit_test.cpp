// Camera fitting: the bounding sphere of what is drawn, and a camera whose projected
// sphere touches the frame's nearer pair of edges (within 2%) at three aspect ratios,
// through the same lookAt and perspective matrices the renderer uses; models 1500 units
// and 1 unit across framed alike; "fit" in scene files and model files as scenes.
#include "scene/camera_fit.h"
#include "scenefile/loader.h"
#include "scene/matrix_stack.h"
#include "scenefile/model_scene.h"

#include "gltf_data.h"
#include "projected_sphere.h"
#include "scene_json.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace vkphong::scene {
namespace {

using test::Extent;
using test::projectedExtent;

TEST(CameraFit, theProjectedSphereTouchesTheNearerFrameEdgesAtEachAspect) {
    const BoundingSphere sphere{{3.0f, -2.0f, 1.0f}, 2.5f};
    Camera camera;
    camera.eye = {10.0f, 4.0f, -7.0f};  // only the direction to the centre matters
    camera.center = {0.0f, 1.0f, 0.0f};
    camera.fovy = 40.0f;
    for (const float aspect : {0.5f, 9.0f / 16.0f, 1.0f, 16.0f / 9.0f}) {
        SCOPED_TRACE(aspect);
        const Camera fitted = fitCamera(camera, sphere, aspect);
        test::expectNear(glm::normalize(fitted.center - fitted.eye), glm::normalize(camera.center - camera.eye), 1e-6);
        test::expectNear(fitted.center, sphere.center, 0.0);
        const Extent e = projectedExtent(fitted, sphere, aspect);
        // Portrait: the horizontal field is the narrower one and the sphere touches its
        // sides; otherwise it touches top and bottom. The other pair is not crossed.
        const double touching = aspect < 1.0f ? e.x : e.y, other = aspect < 1.0f ? e.y : e.x;
        EXPECT_NEAR(touching, 1.0, 0.02);
        EXPECT_LE(std::max(e.x, e.y), 1.0 + 1e-4);
        EXPECT_LE(other, 1.0 + 1e-4);
        EXPECT_TRUE(e.depthInside);  // near and far enclose the sphere
    }
}

TEST(CameraFit, theDistanceIsTheRadiusOverTheSineOfHalfTheNarrowerField) {
    const BoundingSphere sphere{{0.0f, 0.0f, 0.0f}, 1.0f};
    Camera camera;
    camera.eye = {0.0f, 0.0f, 1.0f};
    camera.fovy = 60.0f;
    EXPECT_NEAR(glm::length(fitCamera(camera, sphere, 2.0f).eye), 1.0 / std::sin(test::rad(30)), 1e-5);
    const double halfH = std::atan(0.5 * std::tan(test::rad(30)));
    EXPECT_NEAR(glm::length(fitCamera(camera, sphere, 0.5f).eye), 1.0 / std::sin(halfH), 1e-5);
    // 1:1 and landscape: the vertical half-field, 20 degrees at fovy 40; 9:16 portrait:
    // the horizontal one, atan(9/16 tan 20).
    camera.fovy = 40.0f;
    const BoundingSphere offCentre{{2.0f, -1.0f, 0.5f}, 3.0f};
    const double vertical = 3.0 / std::sin(test::rad(20));
    const double portrait = 3.0 / std::sin(std::atan(9.0 / 16.0 * std::tan(test::rad(20))));
    for (const auto& [aspect, distance] : {std::pair{1.0f, vertical}, {16.0f / 9.0f, vertical}, {9.0f / 16.0f, portrait}}) {
        SCOPED_TRACE(aspect);
        const Camera fitted = fitCamera(camera, offCentre, aspect);
        EXPECT_NEAR(glm::distance(fitted.eye, fitted.center), distance, 1e-5 * distance);
        EXPECT_NEAR(fitted.near, 0.99 * (distance - 3.0), 1e-5 * distance);
        EXPECT_NEAR(fitted.far, 1.01 * (distance + 3.0), 1e-5 * distance);
    }
}

TEST(CameraFit, drawnBoundsAreCentredOnTheBoxAroundWorldSpaceVertices) {
    const Scene s = scenefile::parseScene(test::withRoot(R"({"children": [
        {"transform": [{"translate": [1, 2, 3]}, {"scale": [2, 2, 2]}], "geometry": [{"mesh": "box", "material": "red"}]},
        {"transform": [{"translate": [1, 2, "theta"]}], "geometry": [{"mesh": "box", "material": "red"}]}]})"),
                               "x.json");
    std::vector<float> values = s.parameterValues();  // theta is 30: the second box at z = 30
    const BoundingSphere b = *drawnBounds(s, values);
    test::expectNear(b.center, glm::vec3(1.0f, 2.0f, (2.0f + 30.5f) / 2.0f), 1e-5);
    // The box around them spans z 2..30.5; the farthest vertices are the big box's corners at z = 2.
    EXPECT_NEAR(b.radius, std::sqrt(1.0 + 1.0 + std::pow((30.5 - 2.0) / 2.0, 2)), 1e-5);
    const Scene empty = scenefile::parseScene(test::withRoot("{}"), "x.json");
    EXPECT_FALSE(drawnBounds(empty, empty.parameterValues()));
}

// A scene of one box of side `size`, `size` from the origin, with `camera`.
Scene boxScene(float size, const std::string& camera) {
    const std::string s = std::to_string(size);
    std::string text = test::withRoot(R"({"geometry": [{"mesh": "box", "material": "red",
        "transform": [{"translate": [)" + s + R"(, 0, 0]}, {"scale": [)" + s + "," + s + "," + s + "]}]}]}");
    return scenefile::parseScene(test::replaced(text, R"({"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]})", camera), "x.json");
}

TEST(CameraFit, aHugeAndATinyModelFillTheFrameAlike) {
    const std::string camera = R"({"fit": true, "direction": [1, 0.8, 1.2], "fovy": 40})";
    const Scene huge = boxScene(1500.0f, camera), tiny = boxScene(1.0f, camera);
    for (const Scene* s : {&huge, &tiny}) {
        EXPECT_TRUE(s->camera.fit);
        const BoundingSphere b = *drawnBounds(*s, s->parameterValues());
        const Extent e = projectedExtent(s->camera, b, 1.0f);
        EXPECT_NEAR(std::max(e.x, e.y), 1.0, 0.02);
        EXPECT_TRUE(e.depthInside);
        // The eye lies along `direction` from the centre, looking back at it.
        test::expectNear(glm::normalize(s->camera.eye - s->camera.center), glm::normalize(glm::vec3(1, 0.8f, 1.2f)), 1e-5);
    }
    EXPECT_NEAR(huge.camera.near / huge.camera.far, tiny.camera.near / tiny.camera.far, 1e-4);
}

TEST(CameraFit, aFitCameraTakesDirectionUpAndFovyOnly) {
    EXPECT_EQ(test::errorOf(test::replaced(test::withRoot("{}"), R"("eye": [0, 0, 5])", R"("fit": true, "eye": [0, 0, 5])")),
              "x.json: camera.eye: unknown field (known: fit, direction, up, fovy, projection, height)");
    EXPECT_EQ(test::errorOf(test::replaced(test::withRoot("{}"), R"({"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]})",
                                           R"({"fit": true, "direction": [0, 2, 0]})")),
              "x.json: camera: up must be non-zero and not parallel to the direction");
    EXPECT_EQ(test::errorOf(test::replaced(test::withRoot("{}"), R"({"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]})",
                                           R"({"fit": "yes"})")),
              "x.json: camera.fit: expected true or false, got a string");
}

TEST(CameraFit, encloseSphereSetsNearAndFarAroundTheSphereFromAnyEye) {
    Camera c;
    c.eye = {0.0f, 0.0f, 10.0f};
    c.center = {0.0f, 0.0f, 0.0f};
    encloseSphere(c, BoundingSphere{{0.0f, 0.0f, -2.0f}, 3.0f});
    EXPECT_FLOAT_EQ(c.near, 9.0f * 0.99f);
    EXPECT_FLOAT_EQ(c.far, 15.0f * 1.01f);
    c.eye = {0.0f, 0.0f, 0.0f};  // inside the sphere: near is a small part of far
    c.center = {0.0f, 0.0f, -1.0f};
    encloseSphere(c, BoundingSphere{{0.0f, 0.0f, -2.0f}, 3.0f});
    EXPECT_FLOAT_EQ(c.far, 5.0f * 1.01f);
    EXPECT_FLOAT_EQ(c.near, c.far * 1e-4f);
}

TEST(ModelFiles, anObjAloneIsASceneWithTheLightKitMaterialAndAFittedCamera) {
    const Scene s = scenefile::sceneForModel(test::gltfData("cube.obj"));
    ASSERT_EQ(s.root.children.size(), 1u);  // the model's node, named for the file
    EXPECT_EQ(s.root.children[0].name, "cube");
    ASSERT_EQ(s.root.children[0].geometry.size(), 1u);
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].name, "default");
    ASSERT_EQ(s.lights.size(), 3u);  // the camera light kit: key, fill, head
    for (const Light& l : s.lights) EXPECT_TRUE(l.followsCamera);
    test::expectNear(s.ambient, glm::vec3(0.1f), 0.0);
    EXPECT_EQ(s.color, ColorEncoding::Srgb);
    EXPECT_TRUE(s.camera.fit);
    EXPECT_NEAR(std::max(projectedExtent(s.camera, *drawnBounds(s, {}), 1.0f).x,
                         projectedExtent(s.camera, *drawnBounds(s, {}), 1.0f).y),
                1.0, 0.02);
    EXPECT_EQ(s.inputFiles, std::vector<std::filesystem::path>{test::gltfData("cube.obj")});
    EXPECT_TRUE(import::isModelFile("a/B.GLB") && import::isModelFile("x.gltf") && import::isModelFile("m.obj"));
    EXPECT_FALSE(import::isModelFile("scene.json"));
}

TEST(ModelFiles, aGltfAloneKeepsItsNodesUnderTheRootAndItsMaterials) {
    scenefile::NodePaths paths;
    const Scene s = scenefile::sceneForModel(test::gltfData("hierarchy.gltf"), {}, &paths);
    ASSERT_EQ(s.root.children.size(), 1u);
    EXPECT_EQ(s.root.children[0].name, "base");
    EXPECT_EQ(paths.of({0}).text(), "nodes[0]");
    EXPECT_EQ(s.materials.at(0).name, "Gold");
    EXPECT_TRUE(s.camera.fit);
}

TEST(ModelFiles, aModelThatDrawsNothingIsRefused) {
    const test::TempDir dir;
    const auto file = dir.write("empty.gltf", R"({"asset": {"version": "2.0"}, "nodes": [{"name": "lonely"}]})");
    try {
        (void)scenefile::sceneForModel(file);
        FAIL() << "accepted";
    } catch (const import::SceneError& e) {
        EXPECT_EQ(std::string(e.what()), file.string() + ": the model draws nothing: none of its nodes holds a mesh");
    }
}

}  // namespace
}  // namespace vkphong::scene
