// The viewer driven by real X key events (xdotool, XTEST): keys do what the README says
// with the panel shown from the first press, F frames what is drawn, F12 writes numbered
// screenshots, and edits to every file a shader read are seen.
#include "viewer_fixture.h"

#include <cmath>
#include <cstdio>
#include <thread>

namespace vkphong::test {
namespace {

class ViewerKeys : public Viewer {
protected:
    fs::path scene = dir / "arm.json";
    void SetUp() override {
        Viewer::SetUp();
        std::ofstream(scene) << readText(kScenes + "/robot_arm.json");
    }
    Process start(std::vector<std::string> extra = {}) const {
        std::vector<std::string> args{"view", scene.string()};
        args.insert(args.end(), kSize.begin(), kSize.end());
        args.insert(args.end(), extra.begin(), extra.end());
        return Process(vkphongBinary(), args, env());
    }
    // Focuses the viewer's window and types `keys` (xdotool names: Tab, shift+Tab, F12).
    void type(const std::vector<std::string>& keys) const {
        ASSERT_FALSE(focusedViewerWindow().empty());
        std::vector<std::string> args{"key", "--delay", "40"};
        args.insert(args.end(), keys.begin(), keys.end());
        const RunResult typed = runCommand("/usr/bin/xdotool", args, xdotoolEnv());
        ASSERT_EQ(typed.status, 0) << typed.err;
    }
};

TEST_F(ViewerKeys, jointKeysWorkWithThePanelShownFromTheFirstTab) {
    Process viewer = start();
    ASSERT_TRUE(viewer.waitForOutput("surface format", 30)) << viewer.err();
    // theta -> phi -> psi -> back to phi; Right +1 step and Up +10 steps of 3 degrees
    // ((150 - -150) / 100): phi 30 -> 63. F1 hides the panel so F12 shoots the scene alone.
    type({"Tab", "Tab", "shift+Tab", "Right", "Up", "F1", "F12"});
    ASSERT_TRUE(viewer.waitForOutput("screenshot written to", 10)) << viewer.out() << viewer.err();
    EXPECT_EQ(viewer.stop(), 0) << viewer.err();
    const Image shot = readPng((dir / "arm-0001.png").string());
    EXPECT_EQ(compare(shot, capture(scene.string(), {"--width", "640", "--height", "360", "--set", "phi=63"}), 0).pixels,
              0);
    EXPECT_EQ(viewer.err().find("validation"), std::string::npos) << viewer.err();
}

// F from an eye far out, where the far plane cuts the arm off, after a slider moved:
// what `capture --fit` gives for the same eye and value at the window's 16:9.
TEST_F(ViewerKeys, frameAllKeyFitsTheViewToWhatTheSlidersDrawLikeCaptureFit) {
    const std::vector<std::string> farEye{"--eye", "60,50,90"};
    Process viewer = start({"--no-ui", farEye[0], farEye[1]});
    ASSERT_TRUE(viewer.waitForOutput("surface format", 30)) << viewer.err();
    type({"Tab", "Up", "F", "F12"});  // phi 30 -> 60 (ten steps of 3 degrees), frame all, shoot
    ASSERT_TRUE(viewer.waitForOutput("screenshot written to", 10)) << viewer.out() << viewer.err();
    EXPECT_EQ(viewer.stop(), 0) << viewer.err();
    const Image shot = readPng((dir / "arm-0001.png").string());
    const Image fitted = capture(scene.string(), {"--width", "640", "--height", "360", "--eye", "60,50,90", "--set",
                                                  "phi=60", "--fit"});
    EXPECT_EQ(compare(shot, fitted, 0).pixels, 0);
    const Image unframed = capture(scene.string(), {"--width", "640", "--height", "360", "--eye", "60,50,90", "--set",
                                                    "phi=60"});
    EXPECT_GT(compare(shot, unframed, 8).pixels, 640 * 360 / 10) << "F moved the camera";
    EXPECT_EQ(viewer.err().find("validation"), std::string::npos) << viewer.err();
}

// O switches to orthographic with the height the perspective view has at the orbit
// centre, 2 |center - eye| tan(fovy / 2) (the arm's camera: eye (6, 5, 9), centre
// (0, 2, 0), fovy 40), the eye kept: what `capture --ortho` of that height gives. A
// second O is the perspective image again.
TEST_F(ViewerKeys, orthoKeySwitchesToTheOrthographicViewOfTheSameSizeAtTheCentre) {
    Process viewer = start({"--no-ui"});
    ASSERT_TRUE(viewer.waitForOutput("surface format", 30)) << viewer.err();
    // One shot at a time: keys that arrive in one poll all act before that frame is drawn.
    type({"o", "F12"});
    ASSERT_TRUE(viewer.waitForOutput("screenshot written to", 20)) << viewer.out() << viewer.err();
    type({"o", "F12"});
    ASSERT_TRUE(waitForOutputCount(viewer, "screenshot written to", 2, 20)) << viewer.out() << viewer.err();
    EXPECT_EQ(viewer.stop(), 0) << viewer.err();
    // In float, as the viewer computes it, and printed so that it reads back the same.
    const float height = 2.0f * std::sqrt(126.0f) * std::tan(40.0f * 3.14159265358979f / 180.0f / 2.0f);
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", double(height));
    const Image ortho = capture(scene.string(), {"--width", "640", "--height", "360", "--ortho", text});
    EXPECT_EQ(compare(readPng((dir / "arm-0001.png").string()), ortho, 0).pixels, 0) << "--ortho " << text;
    const Image perspective = capture(scene.string());
    EXPECT_EQ(compare(readPng((dir / "arm-0002.png").string()), perspective, 0).pixels, 0);
    EXPECT_GT(compare(ortho, perspective, 8).pixels, 640 * 360 / 100) << "the projections differ";
    EXPECT_EQ(viewer.err().find("validation"), std::string::npos) << viewer.err();
}

TEST_F(ViewerKeys, f12WritesNumberedScreenshotsBesideTheSceneAndSaysWhere) {
    std::ofstream(dir / "arm-0001.png") << "taken";  // an earlier one is never overwritten
    Process viewer = start({"--no-ui"});
    ASSERT_TRUE(viewer.waitForOutput("surface format", 30)) << viewer.err();
    type({"F12"});
    ASSERT_TRUE(viewer.waitForOutput("screenshot written to " + (dir / "arm-0002.png").string(), 10)) << viewer.out();
    type({"F12"});
    ASSERT_TRUE(viewer.waitForOutput("screenshot written to " + (dir / "arm-0003.png").string(), 10)) << viewer.out();
    EXPECT_EQ(viewer.stop(), 0) << viewer.err();
    EXPECT_EQ(readText(dir / "arm-0001.png"), "taken");
    const Image captured = capture(scene.string());
    EXPECT_EQ(compare(readPng((dir / "arm-0002.png").string()), captured, 0).pixels, 0);
    EXPECT_EQ(compare(readPng((dir / "arm-0003.png").string()), captured, 0).pixels, 0);
}

// With the panel hidden no ImGui frame runs (ImguiLayer::idle): F1 brings it back drawn
// over the scene in its own box, and a second F1 is capture's image again. F12 comes a
// while after F1: ImGui draws a window that has never been shown from its second frame on.
TEST_F(ViewerKeys, aPanelHiddenFromTheStartComesBackAndGoesAgain) {
    Process viewer = start({"--no-ui"});
    ASSERT_TRUE(viewer.waitForOutput("surface format", 30)) << viewer.err();
    type({"F1"});
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    type({"F12"});
    ASSERT_TRUE(viewer.waitForOutput("screenshot written to", 20)) << viewer.out() << viewer.err();
    type({"F1", "F12"});
    ASSERT_TRUE(waitForOutputCount(viewer, "screenshot written to", 2, 20)) << viewer.out() << viewer.err();
    EXPECT_EQ(viewer.stop(), 0) << viewer.err();
    const Image captured = capture(scene.string());
    const Difference shown = compare(readPng((dir / "arm-0001.png").string()), captured, 0);
    EXPECT_GT(shown.pixels, 20000);  // the panel is there, in its box at the top left
    EXPECT_GE(shown.minX, 8);
    EXPECT_LT(shown.maxX, 8 + 360 + 2);
    EXPECT_LT(shown.maxY, 360);
    EXPECT_EQ(compare(readPng((dir / "arm-0002.png").string()), captured, 0).pixels, 0);
}

TEST_F(ViewerKeys, editingAnIncludeOfACustomShaderReloadsIt) {
    // my.frag includes lib.glsl beside it; only lib.glsl is edited.
    std::ofstream(dir / "lib.glsl") << "vec3 tint() { return vec3(1.0, 0.0, 0.0); }\n";
    std::ofstream(dir / "my.frag") << "#version 460\n#extension GL_GOOGLE_include_directive : require\n"
                                      "#include \"lib.glsl\"\nlayout(location = 0) out vec4 color;\n"
                                      "void main() { color = vec4(tint(), 1.0); }\n";
    Process viewer = start({"--no-ui", "--frag", (dir / "my.frag").string()});
    ASSERT_TRUE(viewer.waitForOutput("surface format", 30)) << viewer.err();
    saveAs(dir / "lib.glsl", "vec3 tint() { return vec3(0.0, 1.0, 0.0); }\n");
    EXPECT_TRUE(viewer.waitForOutput("shaders reloaded", 10)) << viewer.out() << viewer.err();
    EXPECT_EQ(viewer.stop(), 0) << viewer.err();
}

// L draws the light markers into the UI layer: with the panel shown, what changes outside
// the panel is a box around where the perspective divide puts the lamp; F1 then hides
// them with the panel, so the screenshot is capture's again. A point light at (2, 0, 0)
// seen from (0, 0, 5), fovy 45, 640 x 360: x = 320 (1 + 2 / (tan(22.5) 16/9 5)) = 493.8, y = 180.
TEST_F(ViewerKeys, lightMarkerKeyDrawsAMarkerWhereTheLampProjectsAndOnlyWithThePanel) {
    std::ofstream(scene) << R"({"format": "vkphong-scene/1",
      "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0], "fovy": 45},
      "materials": {"grey": {"kd": [0.5, 0.5, 0.5]}},
      "lighting": {"lights": [{"type": "point", "position": [2, 0, 0], "intensity": [1, 0.8, 0.2]}]},
      "root": {"geometry": [{"mesh": "box", "material": "grey", "transform": [{"scale": [0.5, 0.5, 0.5]}]}]}})";
    Process viewer = start();
    ASSERT_TRUE(viewer.waitForOutput("surface format", 30)) << viewer.err();
    // One shot at a time: presses between two frames would all land in the later one.
    type({"F12"});
    ASSERT_TRUE(viewer.waitForOutput("arm-0001.png", 10)) << viewer.out() << viewer.err();
    type({"l", "F12"});
    ASSERT_TRUE(viewer.waitForOutput("arm-0002.png", 10)) << viewer.out() << viewer.err();
    type({"F1", "F12"});
    ASSERT_TRUE(viewer.waitForOutput("arm-0003.png", 10)) << viewer.out() << viewer.err();
    EXPECT_EQ(viewer.stop(), 0) << viewer.err();
    const Image plain = readPng((dir / "arm-0001.png").string()), marked = readPng((dir / "arm-0002.png").string());
    int minX = 640, maxX = -1, minY = 360, maxY = -1;
    for (int y = 0; y < 360; ++y) {
        for (int x = 8 + 360 + 2; x < 640; ++x) {  // right of the panel's box
            bool differs = false;
            for (int c = 0; c < 3; ++c) differs |= plain.channel(x, y, c) != marked.channel(x, y, c);
            if (!differs) continue;
            minX = std::min(minX, x), maxX = std::max(maxX, x), minY = std::min(minY, y), maxY = std::max(maxY, y);
        }
    }
    ASSERT_GE(maxX, minX) << "no marker drawn";
    EXPECT_NEAR(minX, 494 - 6, 2) << "the dot's outline, 6 px round the lamp";
    EXPECT_NEAR(maxY, 180 + 6, 2);
    EXPECT_LE(maxX, 494 + 7 + 10) << "the label is to the right of the dot";
    EXPECT_GE(minY, 180 - 16 - 2) << "and above it";
    EXPECT_EQ(compare(readPng((dir / "arm-0003.png").string()), capture(scene.string()), 0).pixels, 0);
}

}  // namespace
}  // namespace vkphong::test

namespace vkphong::test {
namespace {

// Issue 20 problem 8 in the window: two left drags of 360 pixels orbit the camera half
// way round a model (0.25 degrees a pixel), and the face the eye then looks at, turned
// from where the view started, is lit by the light kit that moved with it (world-fixed
// lights lit it by ambient alone).
TEST_F(ViewerKeys, orbitingAModelKeepsTheFaceTowardsTheCameraLit) {
    for (const char* file : {"cube_assimp.obj", "cube_assimp.mtl"})
        fs::copy_file(kScenes + "/../../tests/data/obj/" + file, dir / file);
    const std::string model = (dir / "cube_assimp.obj").string();
    std::vector<std::string> args{"view", model, "--no-ui", "--eye", "0,0,4", "--center", "0,0,0"};
    args.insert(args.end(), kSize.begin(), kSize.end());
    Process viewer(vkphongBinary(), args, env());
    ASSERT_TRUE(viewer.waitForOutput("surface format", 30)) << viewer.err();
    const RunResult found = runCommand("/usr/bin/xdotool", {"search", "--sync", "--name", "^vkphong"}, xdotoolEnv());
    ASSERT_EQ(found.status, 0) << found.err;
    const std::string window = found.out.substr(0, found.out.find('\n'));
    for (int drag = 0; drag < 2; ++drag) {
        const RunResult moved = runCommand(
            "/usr/bin/xdotool", {"mousemove", "--window", window, "--sync", "140", "180", "mousedown", "1", "sleep", "0.3",
                                 "mousemove", "--window", window, "--sync", "500", "180", "sleep", "0.3", "mouseup", "1",
                                 "sleep", "0.3"},
            xdotoolEnv());
        ASSERT_EQ(moved.status, 0) << moved.err;
    }
    type({"F12"});
    ASSERT_TRUE(viewer.waitForOutput("screenshot written to", 10)) << viewer.out() << viewer.err();
    EXPECT_EQ(viewer.stop(), 0) << viewer.err();
    const Image shot = readPng((dir / "cube_assimp-0001.png").string());
    ASSERT_EQ(shot.width, 640);
    // The -z face seen head-on: kd 0.6 lit 0.894, about 200 in sRGB; ambient alone is 0.
    EXPECT_GT(shot.channel(320, 180, 1), 150);
    EXPECT_EQ(viewer.err().find("validation"), std::string::npos) << viewer.err();
}

}  // namespace
}  // namespace vkphong::test
