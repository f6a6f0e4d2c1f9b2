// --ortho HEIGHT (docs/cli.md, "Additions"): an orthographic view HEIGHT units high. Checked on
// the PNG: a box covers side / HEIGHT of the rows at any eye distance, equals the same
// camera written in the scene file, and each bad value is refused with exit 2.
#include "cli_fixture.h"

#include "png_compare.h"

#include <cmath>

namespace vkphong::test {
namespace {

// A box 2 units on a side at the origin, every face lighter than the black background.
const std::string kBoxScene = R"({ "format": "vkphong-scene/1",
    "camera": CAMERA,
    "lighting": { "ambient": [0.3, 0.3, 0.3], "lights": [ { "type": "directional", "to_light": [0.3, 0.5, 1] } ] },
    "materials": { "m": { "ka": [1, 1, 1], "kd": [0.7, 0.7, 0.7] } },
    "root": { "transform": [ { "scale": [2, 2, 2] } ], "geometry": [ { "mesh": "box", "material": "m" } ] } })";
const std::string kFront = R"({ "eye": [0, 0, 10], "center": [0, 0, 0], "up": [0, 1, 0] })";

class Ortho : public Cli {
protected:
    fs::path boxScene(const std::string& name, const std::string& camera) const {
        return writeWithCamera(name, kBoxScene, camera);
    }
    Image capture(const fs::path& scene, const std::string& out, std::vector<std::string> extra) const {
        return captureImage(scene, out, 200, 100, std::move(extra));
    }
};

// The box's front face, 2 units, is 2/4 of 100 rows high and, the view 4 * 2 = 8 units
// wide, 2/8 of 200 columns wide, centred: the same at 10 and at 40 units away.
TEST_F(Ortho, orthoFourShowsATwoUnitBoxAtTheSameSizeAtAnyDistance) {
    const fs::path scene = boxScene("box.json", kFront);
    const Image nearer = capture(scene, "near.png", {"--ortho", "4"});
    const Difference box = drawnBox(nearer);
    EXPECT_EQ(box.minY, 25);
    EXPECT_EQ(box.maxY, 74);
    EXPECT_EQ(box.minX, 75);
    EXPECT_EQ(box.maxX, 124);
    EXPECT_EQ(box.pixels, 50 * 50);
    const Image farther = capture(scene, "far.png", {"--ortho", "4", "--eye", "0,0,40"});
    EXPECT_EQ(compare(nearer, farther, 0).pixels, 0);
    // In perspective the nearer eye shows it larger.
    EXPECT_GT(drawnBox(capture(scene, "p10.png", {})).pixels,
              drawnBox(capture(scene, "p40.png", {"--eye", "0,0,40"})).pixels);
}

TEST_F(Ortho, orthoEqualsTheOrthographicCameraInTheSceneFile) {
    const fs::path fromFile = boxScene("file.json", R"({ "eye": [3, 4, 10], "center": [0, 0, 0], "up": [0, 1, 0],
        "projection": "orthographic", "height": 5 })");
    const fs::path scene = boxScene("box.json", kFront);
    const Image a = capture(fromFile, "a.png", {});
    const Image b = capture(scene, "b.png", {"--eye", "3,4,10", "--ortho", "5"});
    EXPECT_EQ(compare(a, b, 0).pixels, 0);
    EXPECT_GT(drawnBox(a).pixels, 0);
}

// --fit with --ortho: the fit chooses the height, the box's bounding sphere (radius
// sqrt 3) touching top and bottom at 2:1.
TEST_F(Ortho, fitChoosesTheHeight) {
    const Difference box = drawnBox(capture(boxScene("box.json", kFront), "fit.png", {"--ortho", "100", "--fit"}));
    const double side = 2.0 / (2.0 * std::sqrt(3.0)) * 100.0;  // the face's rows: 2 / H of 100
    EXPECT_NEAR(box.maxY - box.minY + 1, side, 1.0);
    EXPECT_NEAR(box.maxX - box.minX + 1, side, 1.0);
}

TEST_F(Ortho, badHeightsAndOrthoWithFovyAreRefused) {
    const std::string out = (dir / "x.png").string();
    const std::string positive = "--ortho: the height must be a finite number greater than 0";
    expectFailure(vkphong({"capture", kRobot, "-o", out, "--ortho", "0"}), 2, positive);
    expectFailure(vkphong({"capture", kRobot, "-o", out, "--ortho", "-1"}), 2, positive);
    expectFailure(vkphong({"capture", kRobot, "-o", out, "--ortho", "inf"}), 2, positive);
    expectFailure(vkphong({"capture", kRobot, "-o", out, "--ortho", "abc"}), 2, "--ortho");
    expectFailure(vkphong({"capture", kRobot, "-o", out, "--ortho", "2", "--fovy", "30"}), 2,
                  "--fovy and --ortho: an orthographic view has no field of view (--ortho gives its height)");
    const fs::path ortho = boxScene("ortho.json", R"({ "eye": [0, 0, 10], "center": [0, 0, 0], "up": [0, 1, 0],
        "projection": "orthographic", "height": 5 })");
    expectFailure(vkphong({"capture", ortho.string(), "-o", out, "--fovy", "30"}), 2,
                  "--fovy: the scene's camera is orthographic");
    expectFailure(vkphong({"view", kRobot, "--ortho", "0"}), 2, positive);
    EXPECT_FALSE(fs::exists(out));
}

TEST_F(Ortho, helpNamesTheOption) {
    for (const char* command : {"capture", "view"}) {
        const RunResult r = vkphong({command, "--help"});
        EXPECT_EQ(r.status, 0);
        EXPECT_NE(r.out.find("--ortho HEIGHT"), std::string::npos) << r.out;
    }
}

}  // namespace
}  // namespace vkphong::test
