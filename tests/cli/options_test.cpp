// Command-line options as a user types them (issue 7): integers that are not integers,
// subcommands that do not exist, --help with defaults, --version with the commit,
// --device by index or whole words.
#include "cli_fixture.h"

#include <algorithm>

namespace vkphong::test {
namespace {

using Options = Cli;

TEST_F(Options, aWidthThatIsNotAnIntegerIsSaidToBeNone) {
    for (const std::string bad : {"abc", "12.5", "7px", ""}) {
        const RunResult r = vkphong({"capture", kRobot, "-o", (dir / "x.png").string(), "--width", bad});
        expectFailure(r, 2, "--width: " + bad + " is not an integer");
    }
    EXPECT_EQ(filesInDir(), 0u);
}

TEST_F(Options, aWidthOutOfRangeNamesTheRange) {
    expectFailure(vkphong({"capture", kRobot, "-o", (dir / "x.png").string(), "--height", "0"}), 2,
                  "--height: 0 is not in range 1 to 16384");
    expectFailure(vkphong({"capture", kRobot, "-o", (dir / "x.png").string(), "--width", "99999999999999999999"}), 2,
                  "--width: 99999999999999999999 is not in range 1 to 16384");
}

TEST_F(Options, negativeViewFramesAreRefused) {
    expectFailure(vkphong({"view", kRobot, "--frames", "-1"}, {"DISPLAY="}), 2, "--frames: -1 is not in range 0");
}

TEST_F(Options, anUnknownSubcommandIsNamed) {
    const RunResult r = vkphong({"bogus"});
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "vkphong: error: unknown subcommand bogus (subcommands: capture, view, shader, info, compare, inspect, probe)\n");
    const RunResult nested = vkphong({"shader", "bogus", "x.frag"});
    EXPECT_EQ(nested.status, 2);
    EXPECT_EQ(nested.err, "vkphong: error: unknown subcommand shader bogus (subcommands: check)\n");
}

TEST_F(Options, helpShowsTheDefaultsAndHidesTestHooks) {
    const RunResult r = vkphong({"view", "--help"});
    EXPECT_EQ(r.status, 0);
    for (const std::string shown : {"=1280", "=720", "--shading TEXT=diffuse", "--samples", "]=1\n", "--no-ui"})
        EXPECT_NE(r.out.find(shown), std::string::npos) << shown << "\n" << r.out;
    EXPECT_EQ(r.out.find("--resize-script"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("=[]"), std::string::npos) << r.out;
}

TEST_F(Options, versionNamesTheGitCommit) {
    const RunResult r = vkphong({"--version"});
    EXPECT_EQ(r.status, 0);
    // "vkphong X.Y.Z (git COMMIT)\n", COMMIT 7+ hex digits, maybe "-dirty", or "unknown".
    // (No std::regex: GCC 12 warns falsely inside it under the asan preset.)
    const std::size_t open = r.out.find(" (git ");
    ASSERT_NE(open, std::string::npos) << r.out;
    const std::string version = r.out.substr(0, open), commit = r.out.substr(open + 6);
    EXPECT_EQ(version.rfind("vkphong ", 0), 0u) << r.out;
    EXPECT_EQ(std::count(version.begin(), version.end(), '.'), 2) << r.out;
    EXPECT_EQ(version.find_first_not_of("0123456789.", 8), std::string::npos) << r.out;
    ASSERT_TRUE(commit.ends_with(")\n")) << r.out;
    std::string hash = commit.substr(0, commit.size() - 2);
    if (hash.ends_with("-dirty")) hash.resize(hash.size() - 6);
    EXPECT_TRUE(hash == "unknown" || (hash.size() >= 7 && hash.find_first_not_of("0123456789abcdef") == std::string::npos))
        << r.out;
}

TEST_F(Options, deviceDigitsAreAnIndexAsInfoListsThem) {
    const RunResult r = vkphong({"info", "--device", "0"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("chosen: [0] llvmpipe"), std::string::npos) << r.out;
    expectFailure(vkphong({"info", "--device", "9"}), 2, "--device \"9\": no device [9]");
}

TEST_F(Options, deviceNamesMatchWholeWordsOnly) {
    EXPECT_EQ(vkphong({"capture", kRobot, "-o", (dir / "x.png").string(), "--width", "8", "--height", "8",
                       "--device", "LLVMpipe"})
                  .status,
              0);
    expectFailure(vkphong({"capture", kRobot, "-o", (dir / "y.png").string(), "--device", "pipe"}), 2,
                  "--device \"pipe\": no usable Vulkan device matches");
    EXPECT_EQ(filesInDir(), 1u);
}

}  // namespace
}  // namespace vkphong::test

namespace vkphong::test {
namespace {

// --eye/--center/--up/--fovy give exactly the image of a scene file with that camera.
TEST_F(Options, cameraOverridesEqualTheSameCameraInTheSceneFile) {
    std::string text = readBytes(kRobot);
    const std::string camera = R"("eye": [6, 5, 9], "center": [0, 2, 0], "up": [0, 1, 0],
              "fovy": 40,)";
    ASSERT_NE(text.find(camera), std::string::npos);
    text.replace(text.find(camera), camera.size(), R"("eye": [-4, 1.5, 3.25], "center": [-0.75, 1, -0.5], "up": [0.1, 1, 0],
              "fovy": 55,)");
    const fs::path edited = write("edited.json", text);
    const std::vector<std::string> size{"--width", "96", "--height", "64", "--no-metadata"};  // files compared whole
    auto capture = [&](std::vector<std::string> args) {
        args.insert(args.end(), size.begin(), size.end());
        const RunResult r = vkphong(args);
        EXPECT_EQ(r.status, 0) << r.err;
        return readBytes(args[3]);
    };
    const std::string fromFile = capture({"capture", edited.string(), "-o", (dir / "a.png").string()});
    const std::string fromOptions =
        capture({"capture", kRobot, "-o", (dir / "b.png").string(), "--eye", "-4,1.5,3.25", "--center",
                 "-0.75,1,-0.5", "--up", "0.1,1,0", "--fovy", "55"});
    EXPECT_EQ(fromFile, fromOptions);
    EXPECT_NE(fromOptions, capture({"capture", kRobot, "-o", (dir / "c.png").string()}));
}

TEST_F(Options, badCameraOverridesAreNamed) {
    const std::string out = (dir / "x.png").string();
    expectFailure(vkphong({"capture", kRobot, "-o", out, "--eye", "1,2"}), 2,
                  "--eye 1,2: expected X,Y,Z (three finite numbers)");
    expectFailure(vkphong({"capture", kRobot, "-o", out, "--center", "0,nan,0"}), 2, "--center 0,nan,0: expected X,Y,Z");
    expectFailure(vkphong({"capture", kRobot, "-o", out, "--eye", "0,2,0", "--center", "0,2,0"}), 2,
                  "--eye/--center: the eye must differ from the centre");
    expectFailure(vkphong({"capture", kRobot, "-o", out, "--up", "6,3,9"}), 2,
                  "--up: must be non-zero and not parallel to the view direction");
    expectFailure(vkphong({"capture", kRobot, "-o", out, "--fovy", "180"}), 2, "--fovy: must be in (0, 180) degrees");
    EXPECT_EQ(filesInDir(), 0u);
}

}  // namespace
}  // namespace vkphong::test

namespace vkphong::test {
namespace {

// A model file where a scene is expected is a scene of its own, framed: assimp's .gltf
// and .glb of one cube give the same image, and it is not empty.
TEST_F(Options, aModelFileAloneIsCapturedFramed) {
    const std::string data = std::string(VKPHONG_SCENES) + "/../../tests/data/gltf/";
    const std::vector<std::string> size{"--width", "96", "--height", "64", "--no-metadata"};  // files compared whole
    auto capture = [&](const std::string& model, const std::string& out) {
        std::vector<std::string> args{"capture", data + model, "-o", (dir / out).string()};
        args.insert(args.end(), size.begin(), size.end());
        const RunResult r = vkphong(args);
        EXPECT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.err, "vkphong: warning: " + data + model +
                             ": extension KHR_materials_pbrSpecularGlossiness is not supported: ignored (drawn as without it)\n");
        return readBytes(dir / out);
    };
    const std::string glb = capture("cube.glb", "glb.png"), gltf = capture("cube.gltf", "gltf.png");
    EXPECT_EQ(glb, gltf);
    const fs::path empty = write("empty.json", R"({"format": "vkphong-scene/1",
        "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]}, "root": {}})");
    ASSERT_EQ(vkphong({"capture", empty.string(), "-o", (dir / "empty.png").string(), "--width", "96", "--height", "64"})
                  .status,
              0);
    EXPECT_NE(glb, readBytes(dir / "empty.png")) << "the cube is in the frame";
}

}  // namespace
}  // namespace vkphong::test
