// capture --pixel X,Y (docs/cli.md, "Additions"; docs/shaders.md, "printf"): a custom
// fragment shader's debugPrintfEXT output for that pixel only, as
// "vkphong: printf (X,Y): TEXT" lines on stderr, through the validation layer's printf.
// Checked against the formula the shader prints, for exactly one invocation, with the
// image unchanged, and each refusal and note.
#include "cli_fixture.h"

#include <algorithm>
#include <cstdio>

namespace vkphong::test {
namespace {

// A box 2 units on a side seen face-on through --ortho 1: its front face covers the
// whole image, once (its back faces are culled), so each pixel has one fragment.
const std::string kBoxScene = R"({ "format": "vkphong-scene/1",
    "camera": { "eye": [0, 0, 10], "center": [0, 0, 0], "up": [0, 1, 0] },
    "lighting": { "ambient": [0.3, 0.3, 0.3], "lights": [ { "type": "directional", "to_light": [0.3, 0.5, 1] } ] },
    "materials": { "m": { "ka": [1, 1, 1], "kd": [0.7, 0.7, 0.7] } },
    "root": { "transform": [ { "scale": [2, 2, 2] } ], "geometry": [ { "mesh": "box", "material": "m" } ] } })";

const std::string kPrintingFrag = R"(#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_debug_printf : require
#include "shared.h"
layout(location = 0) out vec4 outColor;
void main() {
    debugPrintfEXT("v=%.3f\nt=%.2f", gl_FragCoord.x * 1000.0 + gl_FragCoord.y * 10.0 + frame.time, frame.time);
    outColor = vec4(gl_FragCoord.xy / 64.0, 0.5, 1.0);
}
)";

// What kPrintingFrag prints at pixel x, y (gl_FragCoord is the pixel's centre) at `time`:
// a line per line of its text.
std::vector<std::string> expectedLines(int x, int y, double time) {
    char value[96], clock[96];
    std::snprintf(value, sizeof value, "vkphong: printf (%d,%d): v=%.3f", x, y, (x + 0.5) * 1000.0 + (y + 0.5) * 10.0 + time);
    std::snprintf(clock, sizeof clock, "vkphong: printf (%d,%d): t=%.2f", x, y, time);
    return {value, clock};
}

// A vertex shader that prints once, for the first vertex of each draw.
const std::string kPrintingVert = R"(#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_debug_printf : require
#include "shared.h"
layout(location = LOCATION_POSITION) in vec3 inPosition;
void main() {
    if (gl_VertexIndex == 0) debugPrintfEXT("vertex 0");
    gl_Position = frame.projection * frame.view * draw.model * vec4(inPosition, 1.0);
}
)";

// The lines of `err` that are printf output.
std::vector<std::string> printfLines(const std::string& err) {
    std::vector<std::string> lines;
    std::istringstream in(err);
    for (std::string line; std::getline(in, line);)
        if (line.rfind("vkphong: printf ", 0) == 0) lines.push_back(line);
    return lines;
}

class PixelPrintf : public Cli {
protected:
    fs::path scene, frag;
    void SetUp() override {
        Cli::SetUp();
        scene = write("box.json", kBoxScene);
        frag = write("print.frag", kPrintingFrag);
    }
    RunResult capture(const std::string& out, std::vector<std::string> extra) const {
        std::vector<std::string> args{"capture", scene.string(), "-o", (dir / out).string(), "--width", "32",
                                      "--height", "16", "--ortho", "1", "--no-metadata"};
        args.insert(args.end(), extra.begin(), extra.end());
        return vkphong(args);
    }
};

TEST_F(PixelPrintf, printsTheShadersFormulaForThatPixelOnly) {
    const RunResult r = capture("a.png", {"--frag", frag.string(), "--time", "0.25", "--pixel", "29,11"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(printfLines(r.err), expectedLines(29, 11, 0.25)) << r.err;
    EXPECT_EQ(r.err.find("validation:"), std::string::npos) << r.err;
    // Another pixel and time: the value follows them.
    const RunResult other = capture("b.png", {"--frag", frag.string(), "--time", "2", "--pixel", "0,15"});
    ASSERT_EQ(other.status, 0) << other.err;
    EXPECT_EQ(printfLines(other.err), expectedLines(0, 15, 2.0)) << other.err;
}

TEST_F(PixelPrintf, theImageIsTheSameWithAndWithoutPixel) {
    ASSERT_EQ(capture("plain.png", {"--frag", frag.string()}).status, 0);
    ASSERT_EQ(capture("printed.png", {"--frag", frag.string(), "--pixel", "5,5"}).status, 0);
    EXPECT_EQ(readBytes(dir / "plain.png"), readBytes(dir / "printed.png"));
}

TEST_F(PixelPrintf, aPixelOutsideTheImageIsExitTwo) {
    expectFailure(capture("x.png", {"--frag", frag.string(), "--pixel", "32,0"}), 2,
                  "--pixel 32,0: outside the 32x16 image (X 0..31, Y 0..15)");
    expectFailure(capture("x.png", {"--frag", frag.string(), "--pixel", "0,16"}), 2, "--pixel 0,16: outside");
    EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST_F(PixelPrintf, aMalformedPixelIsExitTwo) {
    for (const char* text : {"6x0", "6,", ",6", "-1,2", "1,2,3", "1.5,2"})
        expectFailure(capture("x.png", {"--frag", frag.string(), "--pixel", text}), 2,
                      std::string("--pixel ") + text + ": expected X,Y, two whole numbers");
}

TEST_F(PixelPrintf, aShaderWithoutPrintfIsANoteAndTheImageIsWritten) {
    const RunResult r = capture("a.png", {"--pixel", "3,4"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err,
              "vkphong: note: --pixel: neither the built-in vertex shader nor the built-in fragment shader calls "
              "debugPrintfEXT: nothing to print\n");
    EXPECT_TRUE(fs::exists(dir / "a.png"));
}

// The vertex shader runs for every vertex whatever the scissor: said once, and its output
// arrives with the fragment shader's.
TEST_F(PixelPrintf, aVertexShaderThatPrintsIsANote) {
    const fs::path vert = write("print.vert", kPrintingVert);
    const RunResult r = capture("a.png", {"--vert", vert.string(), "--frag", frag.string(), "--pixel", "3,4"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("vkphong: note: --pixel: " + vert.string() +
                         " calls debugPrintfEXT: it prints for every vertex drawn, not only for the pixel\n"),
              std::string::npos)
        << r.err;
    const std::vector<std::string> lines = printfLines(r.err);
    EXPECT_NE(std::find(lines.begin(), lines.end(), "vkphong: printf (3,4): vertex 0"), lines.end()) << r.err;
    EXPECT_NE(std::find(lines.begin(), lines.end(), expectedLines(3, 4, 0.0)[0]), lines.end()) << r.err;
}

TEST_F(PixelPrintf, aPixelNothingIsDrawnAtIsANote) {
    // In perspective from 10 units the box covers the middle only, not the corner.
    const RunResult r = vkphong({"capture", scene.string(), "-o", (dir / "a.png").string(), "--width", "64",
                                 "--height", "32", "--frag", frag.string(), "--pixel", "0,0"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(printfLines(r.err).empty()) << r.err;
    EXPECT_NE(r.err.find("vkphong: note: --pixel: 0,0: nothing printed there"), std::string::npos) << r.err;
}

TEST_F(PixelPrintf, pixelIsNotForABatch) {
    expectFailure(capture("f%d.png", {"--frag", frag.string(), "--frames", "0:1", "--pixel", "1,1"}), 2,
                  "--pixel: not with a batch");
}

}  // namespace
}  // namespace vkphong::test
