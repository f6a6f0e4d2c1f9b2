// The shader playground (docs/cli.md, "Shader playground"; docs/shaders.md): the clock and
// frame uniforms, the no-scene mode and the post pass, checked on the PNGs capture writes
// against what the shaders' formulas give.
#include "cli_fixture.h"

#include "png_compare.h"

#include <algorithm>
#include <cmath>

namespace vkphong::test {
namespace {

const fs::path kExperiments = fs::path(kScenes) / ".." / ".." / "shaders" / "experiments";

const std::string kHeader = "#version 460\n#extension GL_GOOGLE_include_directive : require\n#include \"shared.h\"\n"
                            "layout(location = 0) out vec4 outColor;\n";

// What the UNORM image stores for v: round(255 v), clamped.
int unorm(double v) { return int(std::lround(255.0 * std::clamp(v, 0.0, 1.0))); }

// A box 2 units on a side, face on, in an orthographic view 4 units high: at 200 x 100
// it covers columns 75-124 and rows 25-74 (tests/cli/ortho_option_test.cpp).
const std::string kBoxScene = R"({ "format": "vkphong-scene/1",
    "camera": { "eye": [0, 0, 10], "center": [0, 0, 0], "up": [0, 1, 0], "projection": "orthographic", "height": 4 },
    "lighting": { "ambient": [0.3, 0.3, 0.3], "lights": [ { "type": "directional", "to_light": [0.3, 0.5, 1] } ] },
    "materials": { "m": { "ka": [1, 1, 1], "kd": [0.7, 0.7, 0.7] } },
    "root": { "transform": [ { "scale": [2, 2, 2] } ], "geometry": [ { "mesh": "box", "material": "m" } ] } })";

class Playground : public Cli {
protected:
    Image run(std::vector<std::string> args, const std::string& out) const {
        args.insert(args.begin(), "capture");
        for (const std::string& a : {std::string("-o"), (dir / out).string(), std::string("--validate")}) args.push_back(a);
        const RunResult r = vkphong(args);
        EXPECT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.err, "");
        return readPng((dir / out).string());
    }
};

// No scene: the shader over the whole image, gl_FragCoord at pixel centres, --time the
// clock, the image size the resolution, frame 0 and no mouse headless.
TEST_F(Playground, aShaderWithNoSceneSeesTheClockTheResolutionAndEachPixelCentre) {
    const fs::path frag = write("clock.frag", kHeader + R"(void main() {
        outColor = vec4(frame.time / 4.0, frame.resolution.x / 1000.0 + frame.resolution.y / 10000.0,
                        (gl_FragCoord.x - 0.5) / 255.0, 1.0 - float(frame.frame) - length(frame.mouse));
    })");
    const Image image = run({"--frag", frag.string(), "--time", "1.5", "--width", "200", "--height", "10"}, "clock.png");
    ASSERT_EQ(image.width, 200);
    for (int x : {0, 1, 77, 199}) {
        EXPECT_EQ(image.channel(x, 3, 0), unorm(1.5 / 4.0)) << x;  // 96
        EXPECT_EQ(image.channel(x, 3, 1), unorm(0.2 + 0.001)) << x;
        EXPECT_EQ(image.channel(x, 3, 2), x) << "gl_FragCoord.x is x + 0.5";
        EXPECT_EQ(image.channel(x, 3, 3), 255) << "frame 0, mouse 0";
    }
}

// A batch of a time-driven shader is deterministic: frame f of --frames at --fps F has
// frame.time f / F and frame.frame f.
TEST_F(Playground, aBatchGivesEachFrameItsTimeAndNumber) {
    const fs::path frag = write("frames.frag", kHeader + R"(void main() {
        outColor = vec4(frame.time / 4.0, float(frame.frame) * 50.0 / 255.0, 0.0, 1.0);
    })");
    std::vector<std::string> args{"capture", "--frag", frag.string(), "--frames", "0:2", "--fps", "2",
                                  "--width", "8", "--height", "8", "-o", (dir / "f%d.png").string()};
    const RunResult r = vkphong(args);
    ASSERT_EQ(r.status, 0) << r.err;
    for (int f = 0; f <= 2; ++f) {
        const Image image = readPng((dir / std::string("f").append(std::to_string(f)).append(".png")).string());
        EXPECT_EQ(image.channel(4, 4, 0), unorm(f / 2.0 / 4.0)) << f;
        EXPECT_EQ(image.channel(4, 4, 1), 50 * f) << f;
    }
}

// The outline example marks both sides of every depth jump: around the face-on box, the
// box's outermost pixels and the background's next to them turn black; everything else is
// the lit image.
TEST_F(Playground, theOutlineExampleFindsTheEdgesOfAFaceOnBox) {
    const fs::path scene = write("box.json", kBoxScene);
    const std::vector<std::string> size{"--width", "200", "--height", "100"};
    std::vector<std::string> plainArgs{scene.string()}, postArgs{scene.string(), "--post",
                                                                 (kExperiments / "outline.frag").string()};
    plainArgs.insert(plainArgs.end(), size.begin(), size.end());
    postArgs.insert(postArgs.end(), size.begin(), size.end());
    const Image plain = run(plainArgs, "plain.png"), post = run(postArgs, "post.png");
    const auto black = [&](int x, int y) {
        return post.channel(x, y, 0) == 0 && post.channel(x, y, 1) == 0 && post.channel(x, y, 2) == 0;
    };
    for (int y : {25, 50, 74}) {
        EXPECT_TRUE(black(74, y) && black(75, y) && black(124, y) && black(125, y)) << y;
        EXPECT_GT(plain.channel(75, y, 0), 0) << "the box was lit there";
    }
    EXPECT_TRUE(black(100, 24) && black(100, 25) && black(100, 74) && black(100, 75));
    // The box's ring of 50 * 4 - 4 pixels changed (the background was black already).
    EXPECT_EQ(compare(plain, post, 0).pixels, 196);
    EXPECT_EQ(plain.channel(100, 50, 0), post.channel(100, 50, 0));
}

// postDepth is the window depth: 1 for the background; the box's front face, at eye
// distance 9 between the fit near and far planes, less.
TEST_F(Playground, thePostPassReadsTheWindowDepth) {
    const fs::path scene = write("box.json", kBoxScene);
    const fs::path frag = write("depth.frag", kHeader + R"(
        layout(set = SET_POST, binding = BINDING_POST_DEPTH) uniform sampler2D postDepth;
        void main() { outColor = vec4(vec3(texelFetch(postDepth, ivec2(gl_FragCoord.xy), 0).r), 1.0); })");
    for (const char* samples : {"1", "4"}) {
        const Image image = run({scene.string(), "--post", frag.string(), "--width", "200", "--height", "100",
                                 "--samples", samples},
                                std::string("depth") + samples + ".png");
        EXPECT_EQ(image.channel(10, 10, 0), 255) << samples;
        EXPECT_LT(image.channel(100, 50, 0), 255) << samples;
    }
}

// The Params block: each member at its comment's default, --uniform changing it, the
// pixel as the shader's formula gives it (values chosen away from rounding ties).
TEST_F(Playground, uniformsStartAtTheirDefaultAndUniformSetsThem) {
    const fs::path frag = write("params.frag", kHeader + R"(
        layout(set = SET_USER, binding = BINDING_PARAMS) uniform Params {
            float gain;  // range 0 2 default 0.5
            vec3 tint;   // default 0,0.2,0
            int bands;   // range 1 10 default 3
        } params;
        void main() { outColor = vec4(params.gain * 0.25, params.tint.y, float(params.bands) / 20.0, 1.0); })");
    const Image defaults = run({"--frag", frag.string(), "--width", "4", "--height", "4"}, "defaults.png");
    EXPECT_EQ(defaults.channel(1, 1, 0), unorm(0.125));
    EXPECT_EQ(defaults.channel(1, 1, 1), unorm(0.2));
    EXPECT_EQ(defaults.channel(1, 1, 2), unorm(0.15));
    const Image set = run({"--frag", frag.string(), "--width", "4", "--height", "4", "--uniform", "gain=1",
                           "--uniform", "tint=0,0.4,0", "--uniform", "bands=7"},
                          "set.png");
    EXPECT_EQ(set.channel(1, 1, 0), unorm(0.25));
    EXPECT_EQ(set.channel(1, 1, 1), unorm(0.4));
    EXPECT_EQ(set.channel(1, 1, 2), unorm(0.35));
    const std::string out = (dir / "x.png").string();
    expectFailure(vkphong({"capture", "--frag", frag.string(), "--uniform", "gian=1", "-o", out}), 2,
                  "--uniform gian: unknown uniform (Params members: gain, tint, bands)");
    expectFailure(vkphong({"capture", "--frag", frag.string(), "--uniform", "tint=1,2", "-o", out}), 2,
                  "--uniform tint: vec3 takes 3 numbers (or one for all), got 2");
    expectFailure(vkphong({"capture", "--frag", frag.string(), "--uniform", "bands=2.5", "-o", out}), 2,
                  "--uniform bands: int takes a whole number");
    expectFailure(vkphong({"capture", "--frag", frag.string(), "--uniform", "gain", "-o", out}), 2,
                  "--uniform \"gain\": expected NAME=VALUE");
    EXPECT_FALSE(fs::exists(out));
}

// A member whose comment gives no default takes the scene parameter of its name's value
// (and its range); the comment's own default wins over it.
TEST_F(Playground, aMemberWithoutADefaultTakesTheSceneParameterOfItsName) {
    std::string text = kBoxScene;
    text.replace(text.find("\"camera\""), 0, R"("parameters": { "gain": { "value": 0.3, "min": 0, "max": 2 } }, )");
    const fs::path scene = write("box.json", text);
    const fs::path post = write("gain.frag", kHeader + R"(
        layout(set = SET_USER, binding = BINDING_PARAMS) uniform Params {
            float gain;
            float other;  // default 0.2
        } params;
        void main() { outColor = vec4(params.gain / 2.0, params.other, 0.0, 1.0); })");
    const Image image = run({scene.string(), "--post", post.string(), "--width", "20", "--height", "10"}, "gain.png");
    EXPECT_EQ(image.channel(1, 1, 0), unorm(0.15));
    EXPECT_EQ(image.channel(1, 1, 1), unorm(0.2));
    const Image set = run({scene.string(), "--post", post.string(), "--width", "20", "--height", "10", "--set",
                           "gain=1.8"},
                          "set.png");
    EXPECT_EQ(set.channel(1, 1, 0), unorm(0.15)) << "the file's value is the default; --set moves the parameter only";
}

// A --texture image read back through a pass-through shader: the stored bytes as they are
// (UNORM), or decoded from sRGB with :srgb. The image is a binary PPM written here, which
// stb_image (the decoder) reads like a PNG.
TEST_F(Playground, aBoundTextureIsSampledAsStoredOrDecodedFromSrgb) {
    const std::vector<int> texels{10, 20, 30, 128, 64, 255, 0, 255, 1, 77, 88, 99};
    std::string ppm = "P6\n2 2\n255\n";
    for (int v : texels) ppm.push_back(char(v));
    write("tex.ppm", ppm);
    const fs::path frag = write("pass.frag", kHeader + R"(
        layout(set = SET_USER, binding = 3) uniform sampler2D tex;
        void main() { outColor = texelFetch(tex, ivec2(gl_FragCoord.xy), 0); })");
    const std::string tex = (dir / "tex.ppm").string();
    const Image stored = run({"--frag", frag.string(), "--width", "2", "--height", "2", "--texture", "tex=" + tex},
                             "stored.png");
    const Image srgb = run({"--frag", frag.string(), "--width", "2", "--height", "2", "--texture",
                            "tex=" + tex + ":srgb"},
                           "srgb.png");
    const auto linear = [](int c) {
        const double v = c / 255.0;
        return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
    };
    for (int i = 0; i < 4; ++i)
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(stored.channel(i % 2, i / 2, c), texels[3 * i + c]) << i << " " << c;
            EXPECT_NEAR(srgb.channel(i % 2, i / 2, c), unorm(linear(texels[3 * i + c])), 1) << i << " " << c;
        }
    const std::string out = (dir / "x.png").string();
    expectFailure(vkphong({"capture", "--frag", frag.string(), "-o", out}), 2,
                  "sampler2D tex (" + frag.string() + ":6) is bound by nothing: give --texture tex=FILE.png");
    expectFailure(vkphong({"capture", "--frag", frag.string(), "--texture", "tx=" + tex, "-o", out}), 2,
                  "--texture tx: unknown texture (samplers: tex)");
    expectFailure(vkphong({"capture", "--frag", frag.string(), "--texture", "tex=" + (dir / "none.png").string(),
                           "-o", out}),
                  2, "--texture tex: ");
    // A --texture image is an input: the command never writes over it.
    const std::string before = readBytes(tex);
    expectFailure(vkphong({"capture", "--frag", frag.string(), "--texture", "tex=" + tex, "-o", tex}), 2,
                  "is an input of this command");
    EXPECT_EQ(readBytes(tex), before);
}

// A custom fragment shader that never reads the mode is told so once; one that does is not.
TEST_F(Playground, anOptionTheFragmentShaderIgnoresIsWarnedAbout) {
    const fs::path shaders = kExperiments / "..";
    const std::string out = (dir / "x.png").string();
    const RunResult ignored = vkphong({"capture", kRobot, "--frag", (shaders / "template.frag").string(), "--shading",
                                       "phong", "--term", "diffuse", "--width", "8", "--height", "8", "-o", out});
    EXPECT_EQ(ignored.status, 0) << ignored.err;
    EXPECT_NE(ignored.err.find("vkphong: warning: --shading phong: " + (shaders / "template.frag").string() +
                               " never reads it"),
              std::string::npos)
        << ignored.err;
    EXPECT_NE(ignored.err.find("vkphong: warning: --term diffuse: "), std::string::npos) << ignored.err;
    EXPECT_EQ(ignored.err.find("--interpolation"), std::string::npos) << "not given: not warned about";
    const RunResult read = vkphong({"capture", kRobot, "--frag", (shaders / "phong.frag").string(), "--shading",
                                    "phong", "--term", "diffuse", "--width", "8", "--height", "8", "-o", out});
    EXPECT_EQ(read.status, 0) << read.err;
    EXPECT_EQ(read.err, "");
}

TEST_F(Playground, badInputIsRefusedNamingTheFileOrTheOption) {
    const fs::path scene = write("box.json", kBoxScene);
    const fs::path broken = write("broken.frag", kHeader + "void main() { outColor = vec4(nope); }\n");
    const std::string out = (dir / "x.png").string();
    const RunResult post = vkphong({"capture", scene.string(), "--post", broken.string(), "-o", out});
    EXPECT_EQ(post.status, 2) << post.err;
    EXPECT_NE(post.err.find(broken.string() + ":5:"), std::string::npos) << post.err;
    expectFailure(vkphong({"capture", "-o", out}), 2, "a SCENE file is required (or --frag F.frag alone");
    const fs::path frag = write("ok.frag", kHeader + "void main() { outColor = vec4(1.0); }\n");
    expectFailure(vkphong({"capture", "--frag", frag.string(), "--post", frag.string(), "-o", out}), 2,
                  "--post: not without a scene");
    expectFailure(vkphong({"capture", "--frag", frag.string(), "--set", "a=1", "-o", out}), 2,
                  "--set: not without a scene (there are no scene parameters)");
    expectFailure(vkphong({"capture", "--frag", frag.string(), "--eye", "0,0,1", "-o", out}), 2,
                  "--eye: not without a scene");
    // The post pass's inputs exist only for a --post shader run after a scene.
    const std::string outline = (kExperiments / "outline.frag").string();
    expectFailure(vkphong({"capture", scene.string(), "--frag", outline, "-o", out}), 2,
                  "postColor (set 3 binding 0) is the post pass's input: only a --post shader");
    expectFailure(vkphong({"capture", "--frag", outline, "-o", out}), 2, "is the post pass's input");
    EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace vkphong::test
