// `vkphong view` under Xvfb: what it presents equals what `capture` writes, the panel
// changes only its own region, resizes keep it presenting, edits reload.
#include "viewer_fixture.h"

#include <array>
#include <cmath>
#include <sys/stat.h>
#include <sys/sysmacros.h>

namespace vkphong::test {
namespace {

class LectureScene : public Viewer, public ::testing::WithParamInterface<std::string> {};

TEST_P(LectureScene, viewWithPanelHiddenPresentsExactlyWhatCaptureWrites) {
    const std::string scene = kScenes + "/" + GetParam();
    const fs::path shot = dir / "view.png";
    expectClean(vkphong({"view", scene, "--frames", "30", "--no-ui", "--screenshot", shot.string()}));
    const Image viewed = readPng(shot.string()), captured = capture(scene);
    ASSERT_EQ(viewed.width, 640);
    ASSERT_EQ(viewed.height, 360);
    EXPECT_EQ(compare(viewed, captured, 0).pixels, 0);
}

INSTANTIATE_TEST_SUITE_P(Scenes, LectureScene,
                         ::testing::Values("connecting_primitives.json", "robot_arm.json", "human_figure.json"));

TEST_F(Viewer, screenshotToStandardOutputIsThePngAloneAndEqualsCapture) {
    const std::string scene = kScenes + "/robot_arm.json";
    const RunResult r = vkphong({"view", scene, "--frames", "3", "--no-ui", "--screenshot", "-"});
    expectClean(r);
    EXPECT_EQ(r.out.rfind("\x89PNG", 0), 0u);  // progress lines went to stderr
    EXPECT_NE(r.err.find("vkphong view: surface format"), std::string::npos) << r.err;
    std::ofstream(dir / "stdout.png", std::ios::binary) << r.out;
    EXPECT_EQ(compare(readPng((dir / "stdout.png").string()), capture(scene), 0).pixels, 0);
}

// The same output rules as capture -o (tests/cli/output_test.cpp): a device node stays
// one, a symlink stays a link and its target gets the PNG.
TEST_F(Viewer, screenshotToADeviceOrASymlinkKeepsThem) {
    const fs::path null = dir / "null";
    if (::mknod(null.c_str(), S_IFCHR | 0666, ::makedev(1, 3)) != 0) GTEST_SKIP() << "mknod needs root";
    const std::string scene = kScenes + "/robot_arm.json";
    expectClean(vkphong({"view", scene, "--frames", "2", "--no-ui", "--screenshot", null.string()}));
    struct stat st {};
    ASSERT_EQ(::lstat(null.c_str(), &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode));

    fs::create_symlink("target.png", dir / "link.png");
    expectClean(vkphong({"view", scene, "--frames", "2", "--no-ui", "--screenshot", (dir / "link.png").string()}));
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir / "link.png")));
    EXPECT_EQ(compare(readPng((dir / "target.png").string()), capture(scene), 0).pixels, 0);
}

// Screenshots say how they were made, as captures do (docs/cli.md, "Additions"): the values
// on screen, the command; --no-metadata leaves the chunks out, the pixels alike.
TEST_F(Viewer, screenshotCarriesTheProvenanceOfWhatIsOnScreen) {
    const std::string scene = kScenes + "/robot_arm.json";
    const fs::path shot = dir / "view.png", bare = dir / "bare.png";
    expectClean(vkphong({"view", scene, "--frames", "3", "--no-ui", "--set", "theta=75", "--shading", "blinn",
                         "--screenshot", shot.string()}));
    const RunResult info = runCommand(vkphongBinary(), {"info", shot.string()});
    ASSERT_EQ(info.status, 0) << info.err;
    EXPECT_NE(info.out.find(R"(vkphong.parameters: {"theta":75,"phi":30,)"), std::string::npos) << info.out;
    EXPECT_NE(info.out.find(R"(vkphong.shading: {"mode":"blinn",)"), std::string::npos) << info.out;
    EXPECT_NE(info.out.find("vkphong.command: "), std::string::npos) << info.out;
    EXPECT_NE(info.out.find(" view "), std::string::npos) << info.out;

    expectClean(vkphong({"view", scene, "--frames", "3", "--no-ui", "--set", "theta=75", "--shading", "blinn",
                         "--no-metadata", "--screenshot", bare.string()}));
    EXPECT_EQ(runCommand(vkphongBinary(), {"info", bare.string()}).out.find("vkphong.parameters"), std::string::npos);
    EXPECT_EQ(compare(readPng(shot.string()), readPng(bare.string()), 0).pixels, 0);
}

TEST_F(Viewer, shownPanelChangesItsOwnRegionAndNothingElse) {
    const std::string scene = kScenes + "/robot_arm.json";
    const fs::path shot = dir / "view.png";
    expectClean(vkphong({"view", scene, "--frames", "30", "--screenshot", shot.string()}));
    const Difference d = compare(readPng(shot.string()), capture(scene), 0);
    EXPECT_GT(d.pixels, 20000);  // the panel is there
    // Everything that differs lies in the panel's box at the top left (x from 8).
    EXPECT_GE(d.minX, 8);
    EXPECT_GE(d.minY, 8);
    EXPECT_LT(d.maxX, 8 + 360 + 2);
    EXPECT_LT(d.maxY, 360);
}

TEST_F(Viewer, resizedWindowKeepsPresentingAtTheNewSize) {
    const fs::path shot = dir / "view.png";
    const RunResult r = runCommand(VKPHONG_BINARY,
                                   {"view", kScenes + "/human_figure.json", "--width", "640", "--height", "360",
                                    "--frames", "55", "--no-ui", "--resize-script", "500x300", "--resize-script", "900x500",
                                    "--resize-script", "320x240", "--screenshot", shot.string()},
                                   env());
    expectClean(r);
    // Sizes change after frames 10, 20, 30, 40, 50: the last one is 900 x 500.
    const Image image = readPng(shot.string());
    EXPECT_EQ(image.width, 900);
    EXPECT_EQ(image.height, 500);
    const Image captured = capture(kScenes + "/human_figure.json", {"--width", "900", "--height", "500"});
    EXPECT_EQ(compare(image, captured, 0).pixels, 0);
}

// After a 1x1 or 2x2 window, ImGui's clamp had pushed the panel off the display for
// good, its title bar out of reach: it comes back, title bar at the top left.
TEST_F(Viewer, thePanelIsBackOnScreenAfterATinyWindow) {
    const std::string scene = kScenes + "/robot_arm.json";
    for (const std::string tiny : {"1x1", "2x2"}) {
        const fs::path shot = dir / ("after-" + tiny + ".png");
        // Frame 10: the tiny size; frame 20: 640 x 360 again; the shot at frame 25.
        expectClean(vkphong({"view", scene, "--frames", "25", "--resize-script", tiny, "--resize-script", "640x360",
                             "--screenshot", shot.string()}));
        const Image image = readPng(shot.string());
        ASSERT_EQ(image.width, 640) << tiny;
        const Difference d = compare(image, capture(scene), 0);
        EXPECT_GT(d.pixels, 20000) << tiny << ": the panel is not there";
        EXPECT_LT(d.maxX, 8 + 360 + 2) << tiny;
        // The title bar (ImGui's dark style: TitleBgActive, 41 74 122) across the top,
        // from the left edge: the panel is whole on screen and can be dragged.
        for (const int x : {4, 200})
            for (const int c : {0, 1, 2})
                EXPECT_EQ(image.channel(x, 8, c), (std::array{41, 74, 122})[c]) << tiny << " x " << x;
    }
}

// "1x1,800x600" is two sizes (sscanf read the first and ignored the rest); anything
// else that is not WxH is refused.
TEST_F(Viewer, aResizeScriptIsReadWhole) {
    const fs::path shot = dir / "view.png";
    expectClean(vkphong({"view", kScenes + "/human_figure.json", "--frames", "25", "--no-ui", "--resize-script",
                         "1x1,320x240", "--screenshot", shot.string()}));
    const Image image = readPng(shot.string());
    EXPECT_EQ(image.width, 320);
    EXPECT_EQ(image.height, 240);
    for (const std::string bad : {"1x1junk", "1x1,", "640x", "0x10", "20000x10", "1x1;800x600"}) {
        const RunResult r = vkphong({"view", kScenes + "/human_figure.json", "--frames", "1", "--resize-script", bad});
        EXPECT_EQ(r.status, 2) << bad;
        EXPECT_EQ(r.err, "vkphong: error: --resize-script " + bad +
                             ": expected WIDTHxHEIGHT (1 to 16384 each), or several separated by commas\n");
    }
}

TEST_F(Viewer, editedSceneIsReloadedAndABrokenEditKeepsTheLastGoodScene) {
    const fs::path scene = dir / "arm.json";
    const std::string original = readText(kScenes + "/robot_arm.json");
    std::ofstream(scene) << original;
    const fs::path shot = dir / "view.png";
    std::vector<std::string> args{"view", scene.string(), "--no-ui", "--screenshot", shot.string()};
    args.insert(args.end(), kSize.begin(), kSize.end());
    Process viewer(VKPHONG_BINARY, args, env());
    ASSERT_TRUE(viewer.waitForOutput("surface format", 30)) << viewer.err();

    std::string edited = original;
    // A new colour for the upper arm (slider values are kept across reloads, colours are not).
    edited.replace(edited.find("[0.80, 0.20, 0.20]"), 18, "[0.20, 0.80, 0.20]");
    saveAs(scene, edited);
    ASSERT_TRUE(viewer.waitForOutput("reloaded", 10)) << viewer.err();
    saveAs(scene, edited.substr(0, edited.size() / 2));  // broken: cut in half
    ASSERT_TRUE(viewer.waitForError("keeping the last good scene", 10)) << viewer.err();
    EXPECT_EQ(viewer.stop(), 0) << viewer.err();

    std::ofstream(dir / "good.json") << edited;
    EXPECT_EQ(compare(readPng(shot.string()), capture((dir / "good.json").string()), 0).pixels, 0);
    EXPECT_EQ(viewer.err().find("validation"), std::string::npos) << viewer.err();
}

TEST_F(Viewer, anEditedObjOfTheSceneReloadsIt) {
    const std::string triangle = "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n";
    std::ofstream(dir / "part.obj") << triangle;
    std::ofstream(dir / "scene.json") << R"({ "format": "vkphong-scene/1",
        "camera": { "eye": [0, 0, 4], "center": [0, 0, 0], "up": [0, 1, 0] },
        "lighting": { "ambient": [0.2, 0.2, 0.2], "lights": [ { "type": "directional", "to_light": [0, 0, 1] } ] },
        "materials": { "m": { "ka": [1, 1, 1], "kd": [0.7, 0.5, 0.3] } },
        "root": { "geometry": [ { "mesh": { "obj": "part.obj" }, "material": "m" } ] } })";
    const fs::path shot = dir / "view.png";
    std::vector<std::string> args{"view", (dir / "scene.json").string(), "--no-ui", "--screenshot", shot.string()};
    args.insert(args.end(), kSize.begin(), kSize.end());
    Process viewer(vkphongBinary(), args, env());
    ASSERT_TRUE(viewer.waitForOutput("surface format", 30)) << viewer.err();
    saveAs(dir / "part.obj", "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3 4\n");  // now a square
    ASSERT_TRUE(viewer.waitForOutput("reloaded", 10)) << viewer.out() << viewer.err();
    EXPECT_EQ(viewer.stop(), 0) << viewer.err();
    EXPECT_EQ(compare(readPng(shot.string()), capture((dir / "scene.json").string()), 0).pixels, 0);
}

// A model of more triangles than a part (render/frame_parts.h): capture draws it in
// parts, the viewer whole (its frames overlap on the device; parts would serialise them),
// and the two images are the same.
TEST_F(Viewer, aModelCaptureDrawsInPartsPresentsWhatCaptureWrites) {
    constexpr int n = 130;  // 2 * 130 * 130 = 33,800 triangles: three parts
    std::ofstream obj(dir / "waves.obj");
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j)
            obj << "v " << i << ' ' << 4.0 * std::sin(i * 0.2) * std::cos(j * 0.15) << ' ' << j << '\n';
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const int a = i * (n + 1) + j + 1, b = a + n + 1;
            obj << "f " << a << ' ' << a + 1 << ' ' << b + 1 << ' ' << b << '\n';
        }
    obj.close();
    const std::string model = (dir / "waves.obj").string();
    const fs::path shot = dir / "view.png";
    expectClean(vkphong({"view", model, "--frames", "5", "--no-ui", "--screenshot", shot.string()}));
    EXPECT_EQ(compare(readPng(shot.string()), capture(model), 0).pixels, 0);
}

// The renderer draws straight into the swapchain image when nothing else reads the
// frame (Renderer::recordInto): with --samples 4 it resolves into it, still capture's.
TEST_F(Viewer, aMultisampledViewPresentsWhatCaptureWrites) {
    const std::string scene = kScenes + "/robot_arm.json";
    const fs::path shot = dir / "view.png";
    expectClean(vkphong({"view", scene, "--samples", "4", "--frames", "5", "--no-ui", "--screenshot", shot.string()}));
    std::vector<std::string> options = kSize;
    options.insert(options.end(), {"--samples", "4"});
    const Image viewed = readPng(shot.string()), captured = capture(scene, options);
    EXPECT_EQ(compare(viewed, captured, 0).pixels, 0);
    EXPECT_GT(compare(viewed, capture(scene), 0).pixels, 0);  // the samples show at the edges
}

// --fit on view is the camera capture --fit uses (one code path: scene_input).
TEST_F(Viewer, fitOptionFramesTheViewAsCaptureDoes) {
    const std::string scene = kScenes + "/robot_arm.json";
    const fs::path shot = dir / "view.png";
    const std::vector<std::string> fit{"--eye", "60,50,90", "--fit"};
    std::vector<std::string> args{"view", scene, "--frames", "5", "--no-ui", "--screenshot", shot.string()};
    args.insert(args.end(), fit.begin(), fit.end());
    expectClean(vkphong(args));
    std::vector<std::string> size = kSize;
    size.insert(size.end(), fit.begin(), fit.end());
    EXPECT_EQ(compare(readPng(shot.string()), capture(scene, size), 0).pixels, 0);
    EXPECT_NE(compare(readPng(shot.string()), capture(scene), 0).pixels, 0);
}

// --gltf-camera on view starts from the model's camera, as on capture.
TEST_F(Viewer, gltfCameraOptionShowsWhatCaptureWrites) {
    const std::string model = kScenes + "/../../tests/data/gltf/hierarchy.gltf";
    const fs::path shot = dir / "view.png";
    std::vector<std::string> args{"view", model, "--frames", "5", "--no-ui", "--screenshot", shot.string(),
                                  "--gltf-camera", "0"};
    expectClean(vkphong(args));
    std::vector<std::string> options = kSize;
    options.insert(options.end(), {"--gltf-camera", "0"});
    EXPECT_EQ(compare(readPng(shot.string()), capture(model, options), 0).pixels, 0);
    EXPECT_NE(compare(readPng(shot.string()), capture(model), 0).pixels, 0);
}

TEST_F(Viewer, brokenSceneIsRefusedBeforeAnyWindowOpens) {
    std::ofstream(dir / "bad.json") << "{ \"format\": \"vkphong-scene/1\" }";
    const RunResult r = vkphong({"view", (dir / "bad.json").string(), "--frames", "1"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("bad.json: missing field \"camera\""), std::string::npos) << r.err;
}

TEST(ViewerWithoutDisplay, failsWithOneClearMessage) {
    const RunResult r = runCommand(VKPHONG_BINARY, {"view", kScenes + "/robot_arm.json", "--frames", "1"},
                                   {"DISPLAY=", "WAYLAND_DISPLAY="});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err.rfind("vkphong: error: cannot open a window", 0), 0u) << r.err;
}

}  // namespace
}  // namespace vkphong::test

namespace vkphong::test {
namespace {

// The shader playground in the window (docs/shaders.md): a post pass over the scene and a
// shader with no scene present what capture writes (a shader that does not read the
// clock, which runs from the start with no scene), --uniform set alike.
TEST_F(Viewer, postPassAndNoSceneShaderPresentWhatCaptureWrites) {
    const std::string outline = kScenes + "/../../shaders/experiments/outline.frag";
    const fs::path gradient = dir / "gradient.frag";
    std::ofstream(gradient) << "#version 460\n#extension GL_GOOGLE_include_directive : require\n#include \"shared.h\"\n"
                               "layout(location = 0) out vec4 outColor;\n"
                               "layout(set = 2, binding = 0) uniform Params { float blue; } params;\n"
                               "void main() { outColor = vec4(gl_FragCoord.xy / frame.resolution, params.blue, 1.0); }\n";
    const std::string wave = gradient.string();
    const std::string scene = kScenes + "/robot_arm.json";
    const fs::path post = dir / "post.png", alone = dir / "alone.png";
    expectClean(vkphong({"view", scene, "--post", outline, "--frames", "5", "--no-ui", "--screenshot", post.string()}));
    std::vector<std::string> postCapture = kSize;
    postCapture.insert(postCapture.end(), {"--post", outline});
    EXPECT_EQ(compare(readPng(post.string()), capture(scene, postCapture), 0).pixels, 0);

    expectClean(vkphong({"view", "--frag", wave, "--uniform", "blue=0.7", "--frames", "5", "--no-ui", "--screenshot",
                         alone.string()}));
    const fs::path out = dir / "wave.png";
    std::vector<std::string> args{"capture", "--frag", wave, "--uniform", "blue=0.7", "-o", out.string()};
    args.insert(args.end(), kSize.begin(), kSize.end());
    const RunResult r = runCommand(VKPHONG_BINARY, args, env());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(compare(readPng(alone.string()), readPng(out.string()), 0).pixels, 0);
}

}  // namespace
}  // namespace vkphong::test

namespace vkphong::test {
namespace {

// docs/shaders.md, "Warnings": a custom fragment shader that never reads the mode it is
// given is named once, with the modes it ignores; one that reads them is not.
TEST_F(Viewer, aModeTheCustomFragmentShaderIgnoresIsNamedOnce) {
    const std::string scene = kScenes + "/robot_arm.json";
    const std::string shaders = kScenes + "/../../shaders/";
    const RunResult ignored = vkphong({"view", scene, "--frag", shaders + "template.frag", "--shading", "phong",
                                       "--term", "diffuse", "--frames", "3", "--no-ui"});
    expectClean(ignored);
    const std::string line = "never reads shading phong, term diffuse";
    const std::size_t first = ignored.out.find(line);
    EXPECT_NE(first, std::string::npos) << ignored.out;
    EXPECT_EQ(ignored.out.find(line, first + 1), std::string::npos) << "once, not per frame";
    const RunResult read = vkphong({"view", scene, "--frag", shaders + "phong.frag", "--shading", "phong", "--frames",
                                    "3", "--no-ui"});
    expectClean(read);
    EXPECT_EQ(read.out.find("never reads"), std::string::npos) << read.out;
}

}  // namespace
}  // namespace vkphong::test

namespace vkphong::test {
namespace {

// debugPrintfEXT in the viewer (docs/shaders.md, "printf"): what the shader prints for the
// pixel under the cursor (0,0 here: Xvfb's cursor never moves) is shown once while it
// stays the same, and the window's pixels are what capture writes.
TEST_F(Viewer, printfOfThePixelUnderTheCursorIsShownOnceAndChangesNoPixel) {
    const fs::path frag = dir / "print.frag";
    std::ofstream(frag) << "#version 460\n#extension GL_GOOGLE_include_directive : require\n"
                           "#extension GL_EXT_debug_printf : require\n#include \"shared.h\"\n"
                           "layout(location = 0) out vec4 outColor;\n"
                           "void main() {\n"
                           "    debugPrintfEXT(\"at %.1f,%.1f half %.2f\", gl_FragCoord.x, gl_FragCoord.y, 0.5);\n"
                           "    outColor = vec4(gl_FragCoord.xy / frame.resolution, 0.25, 1.0);\n"
                           "}\n";
    const fs::path shot = dir / "view.png";
    const RunResult r = vkphong({"view", "--frag", frag.string(), "--frames", "40", "--no-ui", "--screenshot",
                                 shot.string()});
    expectClean(r);
    const std::string line = "vkphong view: printf (0,0): at 0.5,0.5 half 0.50\n";
    const std::size_t first = r.out.find(line);
    EXPECT_NE(first, std::string::npos) << r.out;
    EXPECT_EQ(r.out.find(line, first + 1), std::string::npos) << "the same lines: shown once";
    const fs::path out = dir / "capture.png";
    std::vector<std::string> args{"capture", "--frag", frag.string(), "-o", out.string()};
    args.insert(args.end(), kSize.begin(), kSize.end());
    ASSERT_EQ(runCommand(VKPHONG_BINARY, args, env()).status, 0);
    EXPECT_EQ(compare(readPng(shot.string()), readPng(out.string()), 0).pixels, 0);
}

}  // namespace
}  // namespace vkphong::test

namespace vkphong::test {
namespace {

// docs/scene_format.md, "Colour encoding": the window shows the bytes capture writes in
// both encodings, a textured model (srgb by default, and --color linear) and a scene
// file (linear by default, and --color srgb), with and without a post pass.
TEST_F(Viewer, theWindowShowsWhatCaptureWritesInBothEncodings) {
    const std::string model = kScenes + "/../../tests/data/gltf/textured_quad.gltf";
    const std::string scene = kScenes + "/robot_arm.json";
    const std::string outline = kScenes + "/../../shaders/experiments/outline.frag";
    const std::vector<std::vector<std::string>> cases{
        {model}, {model, "--color", "linear"}, {scene, "--color", "srgb"}, {scene, "--color", "srgb", "--post", outline}};
    for (const std::vector<std::string>& c : cases) {
        const fs::path shot = dir / "view.png";
        std::vector<std::string> view{"view"};
        view.insert(view.end(), c.begin(), c.end());
        view.insert(view.end(), {"--frames", "5", "--no-ui", "--screenshot", shot.string()});
        expectClean(vkphong(view));
        std::vector<std::string> options = kSize;
        options.insert(options.end(), c.begin() + 1, c.end());
        EXPECT_EQ(compare(readPng(shot.string()), capture(c[0], options), 0).pixels, 0) << c.size() << " " << c.back();
    }
}

}  // namespace
}  // namespace vkphong::test
