// The viewer's instruments under Xvfb (docs/instruments.md): the depth and ID views'
// pixels against the mapping and the geometry, draw stepping against capture of a scene
// of only those draws, the probe of a clicked pixel against the CPU equation, and the
// term key against capture --term.
#include "viewer_fixture.h"

#include <cmath>
#include <cstdio>

namespace vkphong::test {
namespace {

// A 2x2x2 box (the unit box scaled 2) centred at (x, 0, z): seen from (0, 0, 5) its
// front face is at eye depth 4 - z.
std::string box(const std::string& name, float x, float z) {
    char text[256];
    std::snprintf(text, sizeof text,
                  R"({ "name": "%s", "transform": [ { "translate": [%g, 0, %g] }, { "scale": [2, 2, 2] } ],
                       "geometry": [ { "mesh": "box", "material": "m" } ] })",
                  name.c_str(), double(x), double(z));
    return text;
}

// One directional light from above the eye (L = (0, 0.6, 0.8)); La, ke, ka, kd chosen so
// that no term is 0 and the sum stays below 1.
std::string sceneOf(const std::vector<std::string>& boxes) {
    std::string children;
    for (const std::string& b : boxes) children.append(children.empty() ? "" : ", ").append(b);
    return R"({ "format": "vkphong-scene/1",
      "camera": { "eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0], "fovy": 45, "near": 0.1, "far": 100 },
      "background": [0.1, 0.2, 0.3],
      "lighting": { "ambient": [0.2, 0.2, 0.2],
                    "lights": [ { "type": "directional", "to_light": [0, 0.6, 0.8], "intensity": [0.9, 0.8, 0.7] } ] },
      "materials": { "m": { "ke": [0.05, 0, 0], "ka": [0.3, 0.2, 0.1], "kd": [0.6, 0.5, 0.4] } },
      "root": { "name": "world", "children": [ )" + children + " ] } }";
}

struct Rgb {
    int r, g, b;
    bool operator==(const Rgb&) const = default;
};
Rgb at(const Image& image, int x, int y) { return {image.channel(x, y, 0), image.channel(x, y, 1), image.channel(x, y, 2)}; }

// viewer/instrument_colors.h's idColor (pinned in instrument_colors_test.cpp).
constexpr Rgb kDraw0{181, 216, 67}, kDraw1{219, 93, 234};

class ViewerInstruments : public Viewer {
protected:
    fs::path write(const std::string& name, const std::string& text) const {
        const fs::path path = dir / name;
        std::ofstream(path) << text;
        return path;
    }
    // xdotool (XTEST) on the viewer's window: a command and its arguments after the
    // window id ({"key", "t"}, {"mousemove", "--sync", "320", "180", "click", "1"}).
    void xdotool(const std::vector<std::string>& args) const {
        const std::string window = focusedViewerWindow();
        ASSERT_FALSE(window.empty());
        std::vector<std::string> all{args[0], "--window", window};
        all.insert(all.end(), args.begin() + 1, args.end());
        const RunResult r = runCommand("/usr/bin/xdotool", all, xdotoolEnv());
        ASSERT_EQ(r.status, 0) << r.err;
    }
    Process start(const fs::path& scene, std::vector<std::string> extra) const {
        std::vector<std::string> args{"view", scene.string()};
        args.insert(args.end(), kSize.begin(), kSize.end());
        args.insert(args.end(), extra.begin(), extra.end());
        return Process(vkphongBinary(), args, env());
    }
};

// Three numbers after `prefix` on a line of `out`.
std::vector<float> numbersAfter(const std::string& out, const std::string& prefix) {
    const std::size_t at = out.find(prefix);
    if (at == std::string::npos) return {};
    float a = 0, b = 0, c = 0;
    if (std::sscanf(out.c_str() + at + prefix.size(), "%f %f %f", &a, &b, &c) != 3) return {};
    return {a, b, c};
}

TEST_F(ViewerInstruments, depthViewShowsAFaceOnBoxAtTheGreyOfItsEyeDepthAndTheBackgroundBlack) {
    const fs::path scene = write("box.json", sceneOf({box("box", 0, 0)}));
    const fs::path shot = dir / "depth.png";
    const RunResult r = vkphong({"view", scene.string(), "--view", "depth", "--frames", "5", "--no-ui", "--screenshot",
                                 shot.string()});
    expectClean(r);
    // The drawn bounds, a sphere of radius sqrt(3) about the origin, 5 from the eye.
    const std::size_t said = r.out.find("depth view: white at eye depth ");
    ASSERT_NE(said, std::string::npos) << r.out;
    float nearZ = 0, farZ = 0;
    ASSERT_EQ(std::sscanf(r.out.c_str() + said, "depth view: white at eye depth %f, black at %f", &nearZ, &farZ), 2);
    EXPECT_NEAR(nearZ, 5.0f - std::sqrt(3.0f), 1e-4f);
    EXPECT_NEAR(farZ, 5.0f + std::sqrt(3.0f), 1e-4f);
    const Image image = readPng(shot.string());
    const int grey = int(std::lround(255.0 * (1.0 - (4.0 - nearZ) / (farZ - nearZ))));  // 201
    EXPECT_EQ(grey, 201);
    for (int dx : {-20, 0, 20}) EXPECT_EQ(at(image, 320 + dx, 180), (Rgb{grey, grey, grey})) << dx;
    EXPECT_EQ(at(image, 5, 5), (Rgb{0, 0, 0}));
}

TEST_F(ViewerInstruments, idViewColoursEachDrawsPixelsAndOnlyThoseTheCaptureCovers) {
    const fs::path scene = write("two.json", sceneOf({box("left", -1.5f, 0), box("right", 1.5f, 0)}));
    const fs::path shot = dir / "ids.png";
    expectClean(vkphong({"view", scene.string(), "--view", "ids", "--frames", "5", "--no-ui", "--screenshot", shot.string()}));
    const Image ids = readPng(shot.string()), lit = capture(scene.string());
    const Rgb background = at(lit, 0, 0);
    long left = 0, right = 0;
    for (int y = 0; y < ids.height; ++y)
        for (int x = 0; x < ids.width; ++x) {
            const Rgb c = at(ids, x, y);
            const bool covered = !(at(lit, x, y) == background);
            ASSERT_EQ(c == (Rgb{0, 0, 0}), !covered) << x << "," << y;
            if (!covered) continue;
            ASSERT_TRUE(c == (x < 320 ? kDraw0 : kDraw1)) << x << "," << y << ": the draw on that side";
            (x < 320 ? left : right) += 1;
        }
    EXPECT_GT(left, 5000);
    EXPECT_EQ(left, right);  // mirror images about the view axis
}

// The far box first, then two nearer ones over it: after k draws the z-buffer holds
// exactly what a scene of those k draws gives.
TEST_F(ViewerInstruments, drawSteppingsImageAfterKDrawsIsCaptureOfOnlyThoseDraws) {
    const std::vector<std::string> boxes{box("far", 0, -2), box("middle", 0.8f, 0), box("near", -0.8f, 1)};
    const fs::path scene = write("three.json", sceneOf(boxes));
    for (const std::size_t k : {std::size_t(0), std::size_t(1), std::size_t(2)}) {
        const fs::path shot = dir / "stepped.png";
        expectClean(vkphong({"view", scene.string(), "--draws", std::to_string(k), "--frames", "5", "--no-ui",
                             "--screenshot", shot.string()}));
        const fs::path alone = write("first.json", sceneOf({boxes.begin(), boxes.begin() + long(k)}));
        const Image stepped = readPng(shot.string()), captured = capture(alone.string());
        EXPECT_EQ(compare(stepped, captured, 0).pixels, 0) << k << " draws";
        EXPECT_GT(compare(stepped, capture(scene.string()), 0).pixels, 1000) << k << " draws: not the whole scene";
    }
}

// With the panel shown, the last draw drawn is outlined (instrument_view.frag's kOutline).
TEST_F(ViewerInstruments, drawSteppingOutlinesTheLastDrawWithThePanelShown) {
    const fs::path scene = write("two.json", sceneOf({box("left", -1.5f, 0), box("right", 1.5f, 0)}));
    const fs::path shot = dir / "outlined.png";
    expectClean(vkphong({"view", scene.string(), "--draws", "2", "--frames", "5", "--screenshot", shot.string()}));
    const Image image = readPng(shot.string());
    const Rgb outline{255, 217, 0};
    // The right box's row through the centre: its left edge is outlined, its inside not.
    int first = -1;
    for (int x = 320; x < 640 && first < 0; ++x)
        if (at(image, x, 180) == outline) first = x;
    ASSERT_GT(first, 320);
    EXPECT_FALSE(at(image, first + 10, 180) == outline);
}

TEST_F(ViewerInstruments, clickedPixelsProbeIsPrintedOnceAndIsTheEquationOfTheFaceOnBox) {
    const fs::path scene = write("box.json", sceneOf({box("box", 0, 0)}));
    Process viewer = start(scene, {"--no-ui"});
    ASSERT_TRUE(viewer.waitForOutput("surface format", 30)) << viewer.err();
    xdotool({"mousemove", "--sync", "320", "180", "click", "1"});
    ASSERT_TRUE(viewer.waitForOutput("  sum ", 10)) << viewer.out() << viewer.err();
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // a second report would show by now
    EXPECT_EQ(viewer.stop(), 0) << viewer.err();
    const std::string out = viewer.out();
    EXPECT_NE(out.find("probe (320,180): node world/box, geometry 0, mesh box, material m\n"), std::string::npos) << out;
    EXPECT_EQ(out.find("probe (", out.find("probe (") + 1), std::string::npos) << "printed once: " << out;
    // N = (0, 0, 1), L.N = 0.8: I = ke + ka La + kd Ld 0.8.
    const float ke[3] = {0.05f, 0, 0}, ka[3] = {0.3f, 0.2f, 0.1f}, kd[3] = {0.6f, 0.5f, 0.4f}, Ld[3] = {0.9f, 0.8f, 0.7f};
    const std::vector<float> probedKe = numbersAfter(out, "  ke "), ambient = numbersAfter(out, "  ka La "),
                             diffuse = numbersAfter(out, "  light 0: diffuse "), sum = numbersAfter(out, "  sum ");
    ASSERT_EQ(sum.size(), 3u) << out;
    ASSERT_EQ(diffuse.size(), 3u) << out;
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(probedKe[c], ke[c], 1e-5f);
        EXPECT_NEAR(ambient[c], ka[c] * 0.2f, 1e-5f);
        EXPECT_NEAR(diffuse[c], kd[c] * Ld[c] * 0.8f, 1e-5f);
        EXPECT_NEAR(sum[c], ke[c] + ka[c] * 0.2f + kd[c] * Ld[c] * 0.8f, 1e-5f);
    }
    // P at the pixel's centre (320.5, 180.5), half a pixel off the axis at depth 4:
    // x = 4 tan(22.5 deg) (16/9) / 640, y = -4 tan(22.5 deg) / 360, on the face z = 1.
    const std::vector<float> P = numbersAfter(out, "  P ");
    ASSERT_EQ(P.size(), 3u) << out;
    const float t = std::tan(22.5f * 3.14159265f / 180.0f);
    EXPECT_NEAR(P[0], 4.0f * t * (16.0f / 9.0f) / 640.0f, 1e-5f);
    EXPECT_NEAR(P[1], -4.0f * t / 360.0f, 1e-5f);
    EXPECT_NEAR(P[2], 1.0f, 1e-5f);
    EXPECT_NE(out.find(", N 0 0 1\n"), std::string::npos) << out;
    EXPECT_NE(out.find("-> 8-bit 138 92 62\n"), std::string::npos) << out;  // 0.542, 0.36, 0.244 of 255
    EXPECT_EQ(viewer.err().find("validation"), std::string::npos) << viewer.err();
}

TEST_F(ViewerInstruments, termKeyCyclesTheImageThroughTheTermsAsCaptureTermShowsThem) {
    const fs::path scene = write("two.json", sceneOf({box("left", -1.5f, 0), box("right", 1.5f, 0)}));
    Process viewer = start(scene, {"--no-ui"});
    ASSERT_TRUE(viewer.waitForOutput("surface format", 30)) << viewer.err();
    const std::vector<std::string> terms{"ke", "ambient", "diffuse"};
    for (std::size_t i = 0; i < terms.size(); ++i) {
        xdotool({"key", "--delay", "40", "t", "F12"});
        ASSERT_TRUE(waitForOutputCount(viewer, "screenshot written to", int(i) + 1, 10)) << viewer.out();
        char name[32];
        std::snprintf(name, sizeof name, "two-%04d.png", int(i) + 1);
        std::vector<std::string> size = kSize;
        size.insert(size.end(), {"--term", terms[i]});
        EXPECT_EQ(compare(readPng((dir / name).string()), capture(scene.string(), size), 0).pixels, 0) << terms[i];
    }
    EXPECT_EQ(viewer.stop(), 0) << viewer.err();
}

// --select tints the node's draws (instrument_view.frag: 40% of kTint over the lit
// pixel) and leaves every other pixel outside the panel as capture draws it.
TEST_F(ViewerInstruments, selectedNodesDrawsAreTintedAndNothingElseOutsideThePanel) {
    const fs::path scene = write("two.json", sceneOf({box("left", -1.5f, 0), box("right", 1.5f, 0)}));
    const fs::path shot = dir / "selected.png";
    expectClean(vkphong({"view", scene.string(), "--select", "world/right", "--frames", "5", "--screenshot", shot.string()}));
    const Image image = readPng(shot.string()), lit = capture(scene.string());
    const Rgb before = at(lit, 480, 180), after = at(image, 480, 180);
    const auto tinted = [](int c, int tint) { return int(std::lround(c * 0.6 + tint * 0.4)); };
    EXPECT_NEAR(after.r, tinted(before.r, 255), 1);
    EXPECT_NEAR(after.g, tinted(before.g, 115), 1);  // kTint (1, 0.45, 0): 0.45 * 255
    EXPECT_NEAR(after.b, tinted(before.b, 0), 1);
    for (const int x : {400, 630}) EXPECT_EQ(at(image, x, 5), at(lit, x, 5)) << x;  // the background
    const RunResult unknown = vkphong({"view", scene.string(), "--select", "world/middle", "--frames", "2"});
    EXPECT_EQ(unknown.status, 2);
    EXPECT_NE(unknown.err.find("--select world/middle: no node of that path"), std::string::npos) << unknown.err;
}

TEST_F(ViewerInstruments, viewsAndTheProbeAreRefusedWithACustomShader) {
    const fs::path scene = write("box.json", sceneOf({box("box", 0, 0)}));
    const RunResult r = vkphong({"view", scene.string(), "--frag", (fs::path(VKPHONG_SCENES) / "../../shaders/phong.frag").string(),
                                 "--view", "depth", "--frames", "2"});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("--view depth: the instruments need the built-in shaders"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace vkphong::test
