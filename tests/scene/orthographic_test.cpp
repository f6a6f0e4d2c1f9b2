// Orthographic cameras: the matrix against glOrtho's closed form mapped to Vulkan clip
// space, the scene file's "projection" and "height" with each refusal, fitting at three
// aspects (the projected sphere touches the tighter pair of edges), the eye the shaders
// get, the orbit camera's dolly, pan and projection switch, and glTF orthographic cameras.
#include "scene/camera_fit.h"
#include "scene/camera_projection.h"
#include "scenefile/loader.h"
#include "scene/matrix_stack.h"
#include "viewer/orbit_camera.h"

#include "gltf_data.h"
#include "projected_sphere.h"
#include "scene_json.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>

namespace vkphong::scene {
namespace {

using test::errorOf;
using test::expectNear;
using test::rows;

constexpr auto kOrtho = Camera::Projection::Orthographic;
constexpr auto kPerspective = Camera::Projection::Perspective;

// glOrtho as the OpenGL 2.1 specification prints it (NDC depth in [-1, 1], +y up) ...
glm::dmat4 glOrtho(double l, double r, double b, double t, double n, double f) {
    return rows(2 / (r - l), 0, 0, -(r + l) / (r - l),  //
                0, 2 / (t - b), 0, -(t + b) / (t - b),  //
                0, 0, -2 / (f - n), -(f + n) / (f - n),  //
                0, 0, 0, 1);
}

// ... and the change to Vulkan's clip space: y flipped (row 0 is the top of the image),
// depth (z + 1) / 2 so that it lies in [0, 1].
const glm::dmat4 kGlToVulkan = rows(1, 0, 0, 0,  //
                                    0, -1, 0, 0,  //
                                    0, 0, 0.5, 0.5,  //
                                    0, 0, 0, 1);

TEST(Orthographic, equalsGlOrthoOfTheCentredVolumeInVulkanClipSpace) {
    for (const float aspect : {1.0f, 16.0f / 9.0f, 9.0f / 16.0f}) {
        SCOPED_TRACE(aspect);
        const double h = 3.5, w = h * aspect;
        expectNear(orthographic(3.5f, aspect, 0.5f, 40.0f), kGlToVulkan * glOrtho(-w / 2, w / 2, -h / 2, h / 2, 0.5, 40),
                   1e-6);
    }
}

TEST(Orthographic, theVolumesCornersGoToTheNdcCornersWithWOne) {
    const float height = 4.0f, aspect = 2.0f, near = 1.0f, far = 9.0f;
    const glm::mat4 p = orthographic(height, aspect, near, far);
    // Top right at the near plane: x = 1, y = -1 (the image's top), depth 0.
    expectNear(p * glm::vec4(4.0f, 2.0f, -near, 1.0f), glm::dvec4(1, -1, 0, 1), 1e-6);
    // Bottom left at the far plane: x = -1, y = 1, depth 1.
    expectNear(p * glm::vec4(-4.0f, -2.0f, -far, 1.0f), glm::dvec4(-1, 1, 1, 1), 1e-6);
}

TEST(Orthographic, aPointsImageDoesNotDependOnItsDepth) {
    const glm::mat4 p = orthographic(2.0f, 1.5f, 0.1f, 100.0f);
    const glm::vec4 nearer = p * glm::vec4(0.3f, -0.4f, -2.0f, 1.0f), farther = p * glm::vec4(0.3f, -0.4f, -80.0f, 1.0f);
    EXPECT_FLOAT_EQ(nearer.x, farther.x);
    EXPECT_FLOAT_EQ(nearer.y, farther.y);
    EXPECT_NEAR(nearer.x, 0.3 / 1.5, 1e-6);
}

Camera lookingDownZ(Camera::Projection projection) {
    Camera c;
    c.eye = {1.0f, 2.0f, 8.0f};
    c.center = {1.0f, 2.0f, 0.0f};
    c.projection = projection;
    c.height = 3.0f;
    c.fovy = 30.0f;
    return c;
}

TEST(Orthographic, theCamerasProjectionPicksTheMatrix) {
    const Camera ortho = lookingDownZ(kOrtho), persp = lookingDownZ(kPerspective);
    expectNear(projectionMatrix(ortho, 1.25f), glm::dmat4(orthographic(3.0f, 1.25f, ortho.near, ortho.far)), 0.0);
    expectNear(projectionMatrix(persp, 1.25f), glm::dmat4(perspective(30.0f, 1.25f, persp.near, persp.far)), 0.0);
}

// V = normalize(xyz - w P), the shaders' rule, is the unit vector to the eye for a
// perspective camera and the view axis reversed, at every P, for an orthographic one.
TEST(Orthographic, theEyeIsTheHomogeneousPointTowardsWhichVPoints) {
    expectNear(homogeneousEye(lookingDownZ(kPerspective)), glm::dvec4(1, 2, 8, 1), 0.0);
    expectNear(homogeneousEye(lookingDownZ(kOrtho)), glm::dvec4(0, 0, 1, 0), 0.0);
}

TEST(Orthographic, theViewHeightAtTheCentreIsTheHeightOrTheFrustumsHeightThere) {
    EXPECT_FLOAT_EQ(viewHeightAtCenter(lookingDownZ(kOrtho)), 3.0f);
    EXPECT_NEAR(viewHeightAtCenter(lookingDownZ(kPerspective)), 2 * 8 * std::tan(test::rad(15)), 1e-5);
}

std::string withCamera(const std::string& camera) {
    return R"({"format": "vkphong-scene/1", "camera": )" + camera + R"(, "root": {}})";
}

TEST(OrthographicScenes, projectionAndHeightAreRead) {
    const Scene s = scenefile::parseScene(withCamera(R"({"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0],
        "projection": "orthographic", "height": 6.5, "near": 1, "far": 20})"), "x.json");
    EXPECT_EQ(s.camera.projection, kOrtho);
    EXPECT_EQ(s.camera.height, 6.5f);
    EXPECT_EQ(s.camera.near, 1.0f);
    EXPECT_EQ(s.camera.far, 20.0f);
    const Scene p = scenefile::parseScene(withCamera(R"({"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0],
        "projection": "perspective", "fovy": 30})"), "x.json");
    EXPECT_EQ(p.camera.projection, kPerspective);
    EXPECT_EQ(p.camera.fovy, 30.0f);
}

TEST(OrthographicScenes, eachBadCameraIsRefusedWithItsPath) {
    const std::string look = R"("eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0], )";
    const std::pair<std::string, std::string> bad[] = {
        {R"("projection": "orthographic")", R"(x.json: camera: missing field "height")"},
        {R"("projection": "orthographic", "height": 0)", "x.json: camera.height: height must be greater than 0"},
        {R"("projection": "orthographic", "height": -2)", "x.json: camera.height: height must be greater than 0"},
        {R"("projection": "orthographic", "height": "2")", "x.json: camera.height: expected a number, got a string"},
        {R"("projection": "orthographic", "height": 2, "fovy": 30)",
         "x.json: camera.fovy: fovy is for perspective cameras; an orthographic one is sized by its height"},
        {R"("height": 2)", R"(x.json: camera.height: height is for orthographic cameras ("projection": "orthographic"))"},
        {R"("projection": "perspective", "height": 2)",
         R"(x.json: camera.height: height is for orthographic cameras ("projection": "orthographic"))"},
        {R"("projection": "isometric")",
         R"(x.json: camera.projection: unknown projection "isometric" (expected perspective or orthographic))"},
        {R"("projection": 1)", "x.json: camera.projection: expected a string, got a number"},
    };
    for (const auto& [fields, message] : bad) {
        const std::string json = withCamera("{" + look + fields + "}");
        EXPECT_EQ(errorOf(json), message) << json;
    }
    const std::string infinite = R"("projection": "orthographic", "height": 1e999)";
    EXPECT_EQ(errorOf(withCamera("{" + look + infinite + "}")), "x.json:1:138: number out of range: 1e999");
}

// A unit box drawn, the camera `camera`.
std::string boxWithCamera(const std::string& camera) {
    return test::replaced(test::withRoot(R"({"geometry": [{"mesh": "box", "material": "red"}]})"),
                          R"({"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]})", camera);
}

TEST(OrthographicScenes, aFittedOrthographicCameraGetsItsHeightFromTheFit) {
    const Scene s = scenefile::parseScene(boxWithCamera(R"({"fit": true, "projection": "orthographic"})"), "x.json");
    EXPECT_EQ(s.camera.projection, kOrtho);
    EXPECT_TRUE(s.camera.fit);
    EXPECT_NEAR(s.camera.height, 2.0 * std::sqrt(3.0) / 2.0, 1e-5);  // the unit box's diameter, at aspect 1
    EXPECT_EQ(errorOf(boxWithCamera(R"({"fit": true, "projection": "orthographic", "height": 3})")),
              "x.json: camera.height: height is chosen by the fit");
    EXPECT_EQ(errorOf(boxWithCamera(R"({"fit": true, "projection": "orthographic", "fovy": 30})")),
              "x.json: camera.fovy: fovy is for perspective cameras; an orthographic one is sized by its height");
}

using test::Extent;
using test::projectedExtent;

TEST(OrthographicFit, theSphereTouchesTheTighterPairOfEdgesAtEachAspect) {
    const BoundingSphere sphere{{3.0f, -2.0f, 1.0f}, 2.5f};
    Camera camera;
    camera.eye = {10.0f, 4.0f, -7.0f};
    camera.center = {0.0f, 1.0f, 0.0f};
    camera.projection = kOrtho;
    camera.height = 100.0f;  // replaced by the fit
    for (const float aspect : {1.0f, 16.0f / 9.0f, 9.0f / 16.0f}) {
        SCOPED_TRACE(aspect);
        const Camera fitted = fitCamera(camera, sphere, aspect);
        EXPECT_EQ(fitted.projection, kOrtho);
        EXPECT_NEAR(fitted.height, 5.0 / std::min(1.0, double(aspect)), 1e-5);  // 2r / min(1, aspect)
        expectNear(glm::normalize(fitted.center - fitted.eye), glm::normalize(camera.center - camera.eye), 1e-6);
        const Extent e = projectedExtent(fitted, sphere, aspect);
        // The outline of a sphere seen orthographically is a circle of radius r, so the
        // tighter pair is touched exactly: the sides when portrait, else top and bottom.
        const double touching = aspect < 1.0f ? e.x : e.y, other = aspect < 1.0f ? e.y : e.x;
        EXPECT_NEAR(touching, 1.0, 1e-4);
        EXPECT_LE(other, 1.0 + 1e-6);
        if (aspect == 1.0f) {
            EXPECT_NEAR(other, 1.0, 1e-4);
        }
        EXPECT_TRUE(e.depthInside);
        EXPECT_GT(glm::distance(fitted.eye, glm::vec3(sphere.center)), sphere.radius);  // the eye is outside
    }
}

TEST(OrthographicFit, aPerspectiveFitLeavesTheHeightAlone) {
    Camera camera = lookingDownZ(kPerspective);
    EXPECT_EQ(fitCamera(camera, BoundingSphere{{0, 0, 0}, 7.0f}, 2.0f).height, 3.0f);
}

TEST(OrthographicOrbit, dollyScalesTheHeightByPointNinePerStepAndLeavesTheEye) {
    const Camera start = lookingDownZ(kOrtho);
    viewer::OrbitCamera orbit(start);
    orbit.dolly(1.0f);
    EXPECT_FLOAT_EQ(orbit.camera().height, 3.0f * 0.9f);
    orbit.dolly(2.0f);
    EXPECT_NEAR(orbit.camera().height, 3.0 * std::pow(0.9, 3), 1e-5);
    orbit.dolly(-3.0f);
    EXPECT_NEAR(orbit.camera().height, 3.0, 1e-5);
    expectNear(orbit.camera().eye, glm::dvec3(start.eye), 0.0);
    EXPECT_EQ(orbit.distance(), 8.0f);
}

TEST(OrthographicOrbit, dollyClampsTheHeightBetweenOnePercentAndHundredTimes) {
    viewer::OrbitCamera orbit(lookingDownZ(kOrtho));
    orbit.dolly(1000.0f);
    EXPECT_FLOAT_EQ(orbit.camera().height, 0.03f);
    orbit.dolly(-5000.0f);
    EXPECT_FLOAT_EQ(orbit.camera().height, 300.0f);
    EXPECT_EQ(orbit.minHeight(), 0.03f);
    EXPECT_EQ(orbit.maxHeight(), 300.0f);
}

TEST(OrthographicOrbit, orbitTurnsTheEyeAsInPerspective) {
    viewer::OrbitCamera ortho(lookingDownZ(kOrtho)), persp(lookingDownZ(kPerspective));
    ortho.orbit(360.0f, -40.0f);
    persp.orbit(360.0f, -40.0f);
    expectNear(ortho.camera().eye, glm::dvec3(persp.camera().eye), 0.0);
    EXPECT_EQ(ortho.camera().projection, kOrtho);
}

// A drag of one viewport height moves the centre by the view's height, as in perspective
// (where that is the frustum's height at the centre).
TEST(OrthographicOrbit, panMovesTheCentreByTheHeightPerViewportHeight) {
    viewer::OrbitCamera orbit(lookingDownZ(kOrtho));
    orbit.pan(0.0f, 600.0f, 600.0f);  // the cursor down a whole viewport: the scene follows
    expectNear(orbit.camera().center, glm::dvec3(1, 2 + 3, 0), 1e-5);
}

TEST(OrthographicOrbit, switchingToOrthographicKeepsTheSizeAtTheCentreAndTheEye) {
    const Camera start = lookingDownZ(kPerspective);
    viewer::OrbitCamera orbit(start);
    orbit.toggleProjection();
    const Camera ortho = orbit.camera();
    EXPECT_EQ(ortho.projection, kOrtho);
    EXPECT_NEAR(ortho.height, 2 * 8 * std::tan(test::rad(15)), 1e-5);
    expectNear(ortho.eye, glm::dvec3(start.eye), 0.0);
    orbit.toggleProjection();
    EXPECT_EQ(orbit.camera().projection, kPerspective);
    expectNear(orbit.camera().eye, glm::dvec3(start.eye), 0.0);
    orbit.toggleProjection();
    orbit.dolly(1.0f);
    orbit.reset();
    EXPECT_EQ(orbit.camera().projection, kPerspective);
}

TEST(OrthographicOrbit, resetRestoresTheHeightAndFrameTakesTheFittedOne) {
    viewer::OrbitCamera orbit(lookingDownZ(kOrtho));
    orbit.dolly(4.0f);
    orbit.reset();
    EXPECT_EQ(orbit.camera().height, 3.0f);
    Camera fitted = fitCamera(orbit.camera(), BoundingSphere{{0, 0, 0}, 2.0f}, 2.0f);
    orbit.frame(fitted);
    EXPECT_EQ(orbit.camera().height, 4.0f);
    EXPECT_EQ(orbit.camera().projection, kOrtho);
}

// hierarchy.gltf with its camera made orthographic (`ortho`'s fields), in `dir`.
std::filesystem::path orthographicModel(const test::TempDir& dir, const std::string& ortho) {
    std::ifstream in(test::gltfData("hierarchy.gltf"));
    nlohmann::json gltf = nlohmann::json::parse(in);
    gltf["cameras"][0] = {{"type", "orthographic"}, {"orthographic", nlohmann::json::parse(ortho)}};
    return dir.write("ortho.gltf", gltf.dump());
}

std::string importingWithItsCamera(const std::filesystem::path& model) {
    return R"({"format": "vkphong-scene/1", "camera": {"gltf": 0},
      "root": {"children": [{"name": "model", "import": ")" + model.string() + R"("}]}})";
}

TEST(OrthographicGltf, anOrthographicGltfCameraIsTwiceYmagHighWithItsNearAndFar) {
    const test::TempDir dir;
    const auto model = orthographicModel(dir, R"({"xmag": 4, "ymag": 1.5, "znear": 0.5, "zfar": 40})");
    const Scene s = scenefile::parseScene(importingWithItsCamera(model), "x.json");
    EXPECT_EQ(s.camera.projection, kOrtho);
    EXPECT_EQ(s.camera.height, 3.0f);
    EXPECT_EQ(s.camera.near, 0.5f);
    EXPECT_EQ(s.camera.far, 40.0f);
}

TEST(OrthographicGltf, aYmagNotAboveZeroOrAFarNotBeyondNearIsRefused) {
    const test::TempDir dir;
    const std::string prefix = "x.json: root.children[0].import: ";
    auto model = orthographicModel(dir, R"({"xmag": 4, "ymag": 0, "znear": 0.5, "zfar": 40})");
    EXPECT_EQ(errorOf(importingWithItsCamera(model)),
              prefix + model.string() + ": cameras[0].orthographic.ymag: ymag must be greater than 0");
    model = orthographicModel(dir, R"({"xmag": 4, "ymag": 1, "znear": 5, "zfar": 5})");
    EXPECT_EQ(errorOf(importingWithItsCamera(model)),
              prefix + model.string() + ": cameras[0].orthographic.zfar: zfar must be greater than znear");
}

}  // namespace
}  // namespace vkphong::scene
