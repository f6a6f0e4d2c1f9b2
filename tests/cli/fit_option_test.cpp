// --fit (docs/cli.md, "Additions"): after the other camera overrides, the camera frames what is
// drawn from the direction it looks, at the image's aspect: checked on the PNG, where the
// sphere's pixels reach the nearer pair of frame edges. And a model file's near and far
// enclose it from whatever eye the overrides give.
#include "cli_fixture.h"

#include "png_compare.h"

namespace vkphong::test {
namespace {

// A sphere of radius 1 at (20, 0, 0), lit from one side with ambient light so that every
// pixel of it is lighter than the black background; the camera looks at the origin and
// misses it. CAMERA replaces the camera.
const std::string kSphereScene = R"({ "format": "vkphong-scene/1",
    "camera": CAMERA,
    "lighting": { "ambient": [0.3, 0.3, 0.3], "lights": [ { "type": "directional", "to_light": [1, 1, 0.2] } ] },
    "materials": { "m": { "ka": [1, 1, 1], "kd": [0.7, 0.7, 0.7] } },
    "root": { "transform": [ { "translate": [20, 0, 0] }, { "scale": [2, 2, 2] } ],
              "geometry": [ { "mesh": "sphere", "material": "m" } ] } })";
const std::string kMissingCamera = R"({ "eye": [0, 0, 10], "center": [0, 0, 0], "up": [0, 1, 0] })";

class Fit : public Cli {
protected:
    fs::path sphereScene(const std::string& name, const std::string& camera) const {
        return writeWithCamera(name, kSphereScene, camera);
    }
    // Captures at W x H and reads the PNG back.
    Image capture(const fs::path& scene, int width, int height, std::vector<std::string> extra = {}) const {
        const std::string out = scene.stem().string() + "-" + std::to_string(width) + "x" + std::to_string(height) +
                                std::to_string(extra.size()) + ".png";
        return captureImage(scene, out, width, height, std::move(extra));
    }
};

// The projected sphere touches the frame in the narrower field (rows for 1:1 and 16:9,
// columns for 9:16) within 2% of the frame, and is a centred disc.
TEST_F(Fit, fitFramesASceneWhoseCameraMissesTheModelAtEachAspect) {
    const fs::path scene = sphereScene("sphere.json", kMissingCamera);
    for (const auto& [width, height] : {std::pair{200, 200}, {320, 180}, {180, 320}}) {
        SCOPED_TRACE(std::to_string(width) + "x" + std::to_string(height));
        EXPECT_EQ(drawnBox(capture(scene, width, height)).pixels, 0) << "the scene's own camera misses the sphere";
        const Difference box = drawnBox(capture(scene, width, height, {"--fit"}));
        ASSERT_GT(box.pixels, 0);
        const bool portrait = height > width;
        const int extent = portrait ? width : height;
        const int low = portrait ? box.minX : box.minY, high = portrait ? box.maxX : box.maxY;
        EXPECT_LE(low, 0.02 * extent);
        EXPECT_GE(high, extent - 1 - 0.02 * extent);
        // Centred and round: as wide as high, so in 16:9 and 9:16 the other pair is not reached.
        EXPECT_NEAR(box.maxX - box.minX, box.maxY - box.minY, 2);
        EXPECT_NEAR(box.minX + box.maxX, width - 1, 2);
        EXPECT_NEAR(box.minY + box.maxY, height - 1, 2);
    }
}

// --eye (with the scene's centre, the origin) gives the direction: the image is the one
// of a "fit" camera with that direction in the file, up to edge rasterisation, and
// another eye shows the sphere's lit side elsewhere.
TEST_F(Fit, fitAfterEyeLooksFromTheEyesDirection) {
    const fs::path scene = sphereScene("sphere.json", kMissingCamera);
    const fs::path fitFile = sphereScene("fit.json", R"({ "fit": true, "direction": [-3, 2, 4] })");
    const Image fromOption = capture(scene, 160, 90, {"--eye", "-3,2,4", "--fit"});
    const Image fromFile = capture(fitFile, 160, 90);
    EXPECT_LE(compare(fromOption, fromFile, 1).pixels, 160 * 90 / 200);
    const Image otherSide = capture(scene, 160, 90, {"--eye", "3,-2,-4", "--fit"});
    EXPECT_GT(compare(fromOption, otherSide, 16).pixels, 160 * 90 / 20) << "the light falls elsewhere";
    // All three framed alike at 16:9: the sphere spans the rows.
    for (const Image* image : {&fromOption, &fromFile, &otherSide}) {
        const Difference box = drawnBox(*image);
        EXPECT_LE(box.minY, 2);
        EXPECT_GE(box.maxY, 87);
    }
}

// --fovy before --fit: a wider field frames the sphere just as fully, so the images of
// fovy 30 and 70 both touch top and bottom.
TEST_F(Fit, fitUsesTheOverriddenFieldOfView) {
    const fs::path scene = sphereScene("sphere.json", kMissingCamera);
    for (const char* fovy : {"30", "70"}) {
        SCOPED_TRACE(fovy);
        const Difference box = drawnBox(capture(scene, 160, 90, {"--fovy", fovy, "--fit"}));
        EXPECT_LE(box.minY, 2);
        EXPECT_GE(box.maxY, 87);
    }
}

TEST_F(Fit, fitOnASceneThatDrawsNothingKeepsItsCamera) {
    const fs::path empty = write("empty.json", R"({"format": "vkphong-scene/1",
        "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]}, "root": {}})");
    const RunResult r = vkphong({"capture", empty.string(), "-o", (dir / "e.png").string(), "--fit", "--width", "16",
                                 "--height", "16"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(drawnBox(readPng((dir / "e.png").string())).pixels, 0);
}

// docs/cli.md: "When the scene is a model file, near and far are chosen to enclose the model
// as seen from the final eye, whatever overrides are given." An eye 20 times further
// out than the fitted one still sees the cube, small and in the middle.
TEST_F(Fit, aModelFileSeenFromAFarEyeIsNotCutByTheFarPlane) {
    const std::string cube = std::string(VKPHONG_SCENES) + "/../../tests/data/gltf/cube.obj";
    const Image image = capture(cube, 200, 200, {"--eye", "20,16,24"});
    const Difference box = drawnBox(image);
    ASSERT_GT(box.pixels, 0) << "the cube is drawn";
    EXPECT_LT(box.maxX - box.minX, 40);
    EXPECT_NEAR(box.minX + box.maxX, 199, 3);
    EXPECT_NEAR(box.minY + box.maxY, 199, 3);
}

// --gltf-camera N: the model's camera N as the starting camera, as "camera": {"gltf": N}
// in a scene file would place it, but at the parameters' values after --set.
const std::string kGltfData = std::string(VKPHONG_SCENES) + "/../../tests/data/gltf/";

// hierarchy.gltf (its camera sits on a node below "arm") imported with a joint on "arm"
// driven by theta; CAMERA and THETA replaced.
class GltfCamera : public Fit {
protected:
    fs::path hierarchy(const std::string& name, const std::string& camera, const std::string& theta) const {
        std::string text = R"({ "format": "vkphong-scene/1", "camera": CAMERA,
            "parameters": { "theta": { "value": THETA } },
            "lighting": { "ambient": [0.3, 0.3, 0.3], "lights": [ { "type": "directional", "to_light": [1, 1, 1] } ] },
            "root": { "children": [ { "import": "HIERARCHY",
                "joints": { "arm": [ { "rotate": { "angle": "theta", "axis": [0, 0, 1] } } ] } } ] } })";
        text.replace(text.find("THETA"), 5, theta);
        text.replace(text.find("HIERARCHY"), 9, kGltfData + "hierarchy.gltf");
        return writeWithCamera(name, text, camera);
    }
};

TEST_F(GltfCamera, optionGivesTheImageOfTheSameCameraInTheSceneFile) {
    const Image inFile = capture(hierarchy("in_file.json", R"({"gltf": 0})", "0"), 160, 120);
    const fs::path other = hierarchy("look_at.json", kMissingCamera, "0");
    EXPECT_NE(compare(capture(other, 160, 120), inFile, 0).pixels, 0) << "the look-at camera sees otherwise";
    EXPECT_GT(drawnBox(inFile).pixels, 0);
    EXPECT_EQ(compare(capture(other, 160, 120, {"--gltf-camera", "0"}), inFile, 0).pixels, 0);
}

// The camera's node is below the joint: --set theta=40 turns the camera with the arm,
// to where the file's camera is with theta 40 in the file.
TEST_F(GltfCamera, optionPlacesTheCameraAfterSet) {
    const Image at40 = capture(hierarchy("at40.json", R"({"gltf": 0})", "40"), 160, 120);
    const fs::path at0 = hierarchy("at0.json", kMissingCamera, "0");
    EXPECT_EQ(compare(capture(at0, 160, 120, {"--set", "theta=40", "--gltf-camera", "0"}), at40, 0).pixels, 0);
    EXPECT_NE(compare(capture(at0, 160, 120, {"--set", "theta=40", "--gltf-camera", "0", "--fovy", "20"}), at40, 0)
                  .pixels,
              0)
        << "the overrides apply after it";
}

TEST_F(GltfCamera, aModelFileAloneStartsFromItsCameraInsteadOfTheFittedOne) {
    const fs::path model = kGltfData + "hierarchy.gltf";
    const Image own = capture(model, 160, 120, {"--gltf-camera", "0"});
    EXPECT_GT(drawnBox(own).pixels, 0);
    EXPECT_NE(compare(own, capture(model, 160, 120), 0).pixels, 0);
}

TEST_F(GltfCamera, aCameraTheModelLacksIsRefusedWithNothingWritten) {
    const std::string out = (dir / "x.png").string();
    const auto refused = [&](const std::string& scene, const std::string& index) {
        return vkphong({"capture", scene, "-o", out, "--gltf-camera", index});
    };
    expectFailure(refused(kGltfData + "hierarchy.gltf", "1"), 2,
                  "--gltf-camera 1: " + kGltfData + "hierarchy.gltf: camera 1 out of range (the first imported model "
                  "has 1 camera)");
    expectFailure(refused(kGltfData + "cube.obj", "0"), 2, "(the first imported model has no cameras)");
    expectFailure(refused(kRobot, "0"), 2, "--gltf-camera 0: " + kRobot + ": no model is imported");
    EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace vkphong::test
