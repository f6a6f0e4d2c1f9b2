// vkphong as outside tools call it (docs/cli.md): exit statuses 0/1/2, one clear
// message on stderr, no output file after a failure, byte-identical captures.
#include "cli_fixture.h"

#include <stb_image.h>

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <unistd.h>

namespace vkphong::test {
namespace {

TEST_F(Cli, captureWritesAnRgbaPngOfTheRequestedSize) {
    const fs::path out = dir / "robot.png";
    const RunResult r = vkphong({"capture", kRobot, "-o", out.string(), "--width", "320", "--height", "180"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");  // validation is on in tests: nothing to report
    int w = 0, h = 0, channels = 0;
    ASSERT_TRUE(stbi_info(out.c_str(), &w, &h, &channels));
    EXPECT_EQ(w, 320);
    EXPECT_EQ(h, 180);
    EXPECT_EQ(channels, 4);
    EXPECT_EQ(filesInDir(), 1u);
}

TEST_F(Cli, twoCapturesOfTheSameInputsAreByteIdentical) {
    // Without metadata: the command line, which names the output, is in it.
    const std::vector<std::string> common{"--width", "200", "--height", "150", "--samples", "4", "--set", "phi=10",
                                          "--no-metadata"};
    std::vector<std::string> a{"capture", kRobot, "-o", (dir / "a.png").string()}, b = a;
    b[3] = (dir / "b.png").string();
    a.insert(a.end(), common.begin(), common.end());
    b.insert(b.end(), common.begin(), common.end());
    ASSERT_EQ(vkphong(a).status, 0);
    ASSERT_EQ(vkphong(b).status, 0);
    EXPECT_EQ(readBytes(dir / "a.png"), readBytes(dir / "b.png"));
}

TEST_F(Cli, setOverridesAreClampedToTheParameterRange) {
    auto capture = [&](const std::string& name, const std::string& set) {
        const fs::path out = dir / name;
        EXPECT_EQ(vkphong({"capture", kRobot, "-o", out.string(), "--width", "96", "--height", "64", "--set", set,
                           "--no-metadata"})
                      .status,
                  0);
        return readBytes(out);
    };
    EXPECT_EQ(capture("huge.png", "theta=1000"), capture("max.png", "theta=180"));  // max 180
    EXPECT_NE(capture("max2.png", "theta=180"), capture("default.png", "theta=30"));
}

TEST_F(Cli, missingSceneFileIsBadInput) {
    const RunResult r = vkphong({"capture", (dir / "nope.json").string(), "-o", (dir / "x.png").string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("nope.json"), std::string::npos) << r.err;
    EXPECT_EQ(filesInDir(), 0u);
}

TEST_F(Cli, brokenSceneNamesFileAndJsonPathAndWritesNothing) {
    const fs::path scene = write("bad.json", readBytes(kRobot).replace(readBytes(kRobot).find("\"axis\": [0, 0, 1]"),
                                                                      17, "\"axis\": [0, 0, 0]"));
    const fs::path out = dir / "out.png";
    const RunResult r = vkphong({"capture", scene.string(), "-o", out.string()});
    expectFailure(r, 2, "bad.json: root.children[1].children[0].transform[1].rotate.axis");
    EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, failedCaptureLeavesAnExistingOutputUntouched) {
    const fs::path out = write("keep.png", "previous contents");
    const fs::path scene = write("syntax.json", "{ \"format\": \"vkphong-scene/1\",\n  \"camera\": [ }");
    const RunResult r = vkphong({"capture", scene.string(), "-o", out.string()});
    expectFailure(r, 2, "syntax.json:2:");
    EXPECT_EQ(readBytes(out), "previous contents");
    EXPECT_EQ(filesInDir(), 2u);
}

TEST_F(Cli, unknownShadingModeIsBadUsage) {
    expectFailure(vkphong({"capture", kRobot, "-o", (dir / "x.png").string(), "--shading", "gooch"}), 2,
                  "--shading gooch: unknown mode (modes: emissive, ambient, diffuse");
    EXPECT_EQ(filesInDir(), 0u);
}

TEST_F(Cli, unknownParameterInSetIsBadInput) {
    expectFailure(vkphong({"capture", kRobot, "-o", (dir / "x.png").string(), "--set", "elbow=3"}), 2,
                  "elbow: unknown parameter");
}

TEST_F(Cli, malformedSetIsBadUsage) {
    expectFailure(vkphong({"capture", kRobot, "-o", (dir / "x.png").string(), "--set", "theta"}), 2, "NAME=VALUE");
}

TEST_F(Cli, unsupportedSampleCountIsBadInput) {
    expectFailure(vkphong({"capture", kRobot, "-o", (dir / "x.png").string(), "--samples", "3"}), 2,
                  "--samples 3: not supported");
    EXPECT_EQ(filesInDir(), 0u);
}

TEST_F(Cli, unwritableOutputIsAFailureAndLeavesNothing) {
    const fs::path out = dir / "missing-folder" / "x.png";
    expectFailure(vkphong({"capture", kRobot, "-o", out.string(), "--width", "64", "--height", "64"}), 1,
                  "cannot write");
    EXPECT_EQ(filesInDir(), 0u);
}

TEST_F(Cli, noVulkanDeviceIsAFailureWithAClearMessage) {
    const RunResult r = vkphong({"capture", kRobot, "-o", (dir / "x.png").string()},
                                {"VK_ICD_FILENAMES=" + (dir / "no-driver.json").string(), "VKPHONG_VALIDATION=0"});
    expectFailure(r, 1, "no Vulkan device");
    EXPECT_EQ(filesInDir(), 0u);
}

TEST_F(Cli, deviceNameThatMatchesNothingIsBadUsage) {
    expectFailure(vkphong({"capture", kRobot, "-o", (dir / "x.png").string(), "--device", "voodoo"}), 2,
                  "--device \"voodoo\": no usable Vulkan device matches (devices: \"llvmpipe");
}

TEST_F(Cli, brokenCustomShaderReportsFileAndLine) {
    const fs::path frag = write("bad.frag", "#version 460\nlayout(location = 0) out vec4 c;\nvoid main() { c = nope; }\n");
    const RunResult r = vkphong({"capture", kRobot, "-o", (dir / "x.png").string(), "--frag", frag.string()});
    expectFailure(r, 2, frag.string() + ":3: ");
    EXPECT_EQ(filesInDir(), 1u);  // only bad.frag
}

TEST_F(Cli, infoShowsTheChosenDeviceAndPushConstantLimit) {
    const RunResult r = vkphong({"info"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("chosen: [0] llvmpipe"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("maxPushConstantsSize           128"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("validation layer: on"), std::string::npos) << r.out;
}

TEST_F(Cli, helpSucceedsAndNoSubcommandIsBadUsage) {
    const RunResult help = vkphong({"capture", "--help"});
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("--samples"), std::string::npos);
    EXPECT_EQ(vkphong({}).status, 2);
    EXPECT_EQ(vkphong({"capture", kRobot}).status, 2);  // -o is required
}

// `vkphong shader check` and custom shaders against the host interface (docs/shaders.md).
const fs::path kShaders = fs::path(VKPHONG_SCENES).parent_path().parent_path() / "shaders";

const std::string kGlslHeader = "#version 460\n#extension GL_GOOGLE_include_directive : require\n";
// A push-constant block without the normal matrix: material lands at 64, not 112.
const std::string kMisplacedPush = kGlslHeader +
                                   "layout(push_constant) uniform P { mat4 model; uint material; } p;\n"
                                   "layout(location = 0) out vec4 outColor;\n"
                                   "void main() { outColor = vec4(float(p.material)); }\n";

TEST_F(Cli, shaderCheckPassesTheBuiltInShadersAndTheTemplatesSilently) {
    const RunResult r = vkphong({"shader", "check", (kShaders / "phong.vert").string(), (kShaders / "phong.frag").string(),
                                 (kShaders / "template.vert").string(), (kShaders / "template.frag").string()});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(r.out, "");
}

TEST_F(Cli, shaderCheckOfABrokenIncludeNamesTheIncludedFileAndLine) {
    write("terms.glsl", "// terms\nvec3 term() { return vec3(1.0) +; }\n");
    const fs::path frag = write("main.frag", kGlslHeader + "#include \"terms.glsl\"\n"
                                                           "layout(location = 0) out vec4 outColor;\n"
                                                           "void main() { outColor = vec4(term(), 1.0); }\n");
    const RunResult r = vkphong({"shader", "check", frag.string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind((dir / "terms.glsl").string() + ":2: ", 0), 0u) << r.err;  // the first line
}

TEST_F(Cli, shaderCheckNamesTheMismatchedPushConstantMember) {
    const fs::path frag = write("push.frag", kMisplacedPush);
    const RunResult r = vkphong({"shader", "check", frag.string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, frag.string() + ":3: push constant member \"material\" is at offset 64, the host puts it at 112\n");
}

TEST_F(Cli, shaderCheckReportsEveryBadFileAndKeepsGoing) {
    const fs::path good = write("ok.frag", kGlslHeader + "layout(location = 0) out vec4 c;\nvoid main() { c = vec4(1.0); }\n");
    const fs::path odd = write("shader.glsl", "void main() {}\n");
    const fs::path push = write("push.frag", kMisplacedPush);
    const RunResult r = vkphong({"shader", "check", odd.string(), (dir / "missing.vert").string(), push.string(),
                                 good.string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(odd.string() + ": unknown shader stage"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find((dir / "missing.vert").string() + ": No such file or directory"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("push constant member \"material\""), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find(good.string()), std::string::npos) << r.err;
    EXPECT_EQ(vkphong({"shader", "check", good.string()}).status, 0);
}

TEST_F(Cli, shaderCheckPairsAFragmentShaderWithTheVertexShaderItRunsAfter) {
    const std::string reads = kGlslHeader + "layout(location = 12) in vec3 tint;\n"
                                            "layout(location = 0) out vec4 outColor;\n"
                                            "void main() { outColor = vec4(tint, 1.0); }\n";
    const fs::path frag = write("tint.frag", reads);
    const RunResult alone = vkphong({"shader", "check", frag.string()});  // after the built-in phong.vert
    EXPECT_EQ(alone.status, 2);
    EXPECT_NE(alone.err.find(frag.string() + ": fragment input \"tint\" at location 12 is not written by phong.vert"),
              std::string::npos)
        << alone.err;
    const fs::path vert = write("tint.vert", kGlslHeader + "layout(location = 0) in vec3 p;\n"
                                                           "layout(location = 12) out vec3 tint;\n"
                                                           "void main() { tint = p; gl_Position = vec4(p, 1.0); }\n");
    const RunResult paired = vkphong({"shader", "check", frag.string(), vert.string()});
    EXPECT_EQ(paired.status, 0) << paired.err;
}

TEST_F(Cli, captureWithAMismatchedFragmentShaderIsBadInputAndWritesNothing) {
    const fs::path frag = write("push.frag", kMisplacedPush);
    const fs::path out = dir / "x.png";
    const RunResult r = vkphong({"capture", kRobot, "-o", out.string(), "--frag", frag.string()});
    expectFailure(r, 2, frag.string() + ":3: push constant member \"material\" is at offset 64, the host puts it at 112");
    EXPECT_FALSE(fs::exists(out));
    EXPECT_EQ(filesInDir(), 1u);  // only push.frag
}

TEST_F(Cli, captureWithAFragmentShaderReadingAnUnwrittenInputIsBadInput) {
    const fs::path frag = write("tint.frag", kGlslHeader + "layout(location = 12) in vec3 tint;\n"
                                                           "layout(location = 0) out vec4 outColor;\n"
                                                           "void main() { outColor = vec4(tint, 1.0); }\n");
    const RunResult r = vkphong({"capture", kRobot, "-o", (dir / "x.png").string(), "--frag", frag.string()});
    expectFailure(r, 2, "fragment input \"tint\" at location 12 is not written by phong.vert");
    EXPECT_EQ(filesInDir(), 1u);  // only tint.frag
}

TEST_F(Cli, captureWithABrokenIncludeIsBadInputNamingTheIncludedFile) {
    write("terms.glsl", "// terms\nvec3 term() { return vec3(1.0) +; }\n");
    const fs::path frag = write("main.frag", kGlslHeader + "#include \"terms.glsl\"\n"
                                                           "layout(location = 0) out vec4 outColor;\n"
                                                           "void main() { outColor = vec4(term(), 1.0); }\n");
    const RunResult r = vkphong({"capture", kRobot, "-o", (dir / "x.png").string(), "--frag", frag.string()});
    expectFailure(r, 2, "vkphong: error: " + (dir / "terms.glsl").string() + ":2: ");
    EXPECT_EQ(filesInDir(), 2u);  // terms.glsl, main.frag
}

TEST_F(Cli, templateShadersRenderWhatTheBuiltInShadersDrawForDiffuse) {
    // The robot arm, a textured model and one with vertex colours.
    const fs::path gltf = fs::path(kScenes) / "../../tests/data/gltf";
    for (const fs::path& scene : {fs::path(kRobot), gltf / "textured_quad.gltf", gltf / "vertex_colors.gltf"}) {
        // The files are compared whole: without metadata, which holds the command line.
        const std::vector<std::string> size{"--width", "160", "--height", "120", "--no-metadata"};
        std::vector<std::string> custom{"capture", scene.string(), "-o", (dir / "template.png").string(),
                                        "--vert", (kShaders / "template.vert").string(),
                                        "--frag", (kShaders / "template.frag").string()};
        std::vector<std::string> builtin{"capture", scene.string(), "-o", (dir / "builtin.png").string(),
                                         "--shading", "diffuse"};
        custom.insert(custom.end(), size.begin(), size.end());
        builtin.insert(builtin.end(), size.begin(), size.end());
        const RunResult a = vkphong(custom), b = vkphong(builtin);
        ASSERT_EQ(a.status, 0) << a.err;
        ASSERT_EQ(b.status, 0) << b.err;
        EXPECT_EQ(a.err, "");  // validation is on: nothing to report
        EXPECT_EQ(readBytes(dir / "template.png"), readBytes(dir / "builtin.png")) << scene;
    }
}

// Every shader in shaders/experiments/, globbed when the test runs: a new experiment is
// checked without a CMake change. Fragment shaders pair with a .vert of the same name.
TEST_F(Cli, everyShaderInTheExperimentsFolderPassesShaderCheck) {
    std::vector<std::string> args{"shader", "check"};
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(kShaders / "experiments", ec))
        if (entry.path().extension() == ".vert" || entry.path().extension() == ".frag")
            args.push_back(entry.path().string());
    if (args.size() == 2) GTEST_SKIP() << "no shaders in " << (kShaders / "experiments").string();
    const RunResult r = vkphong(args);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
}

}  // namespace
}  // namespace vkphong::test

namespace vkphong::test {

// --time T gives each tracked parameter its track's value at T (here at keys, so the
// values are exact), the same picture as the scene without animation at those --set values;
// --set then overrides a tracked parameter.
TEST_F(Cli, timeTakesTheTracksValuesAndSetOverridesThem) {
    const std::string animated = kScenes + "/robot_arm_animated.json";
    const std::vector<std::string> common{"--width", "160", "--height", "120", "--no-metadata"};
    const auto capture = [&](const std::string& scene, const std::string& out, std::vector<std::string> extra) {
        std::vector<std::string> args{"capture", scene, "-o", (dir / out).string()};
        args.insert(args.end(), common.begin(), common.end());
        args.insert(args.end(), extra.begin(), extra.end());
        const RunResult r = vkphong(args);
        EXPECT_EQ(r.status, 0) << r.err;
    };
    // t = 2: theta = -180 + 2 * 45 = -90, phi = 70, psi = -100 (keys of robot_arm_animated.json).
    capture(animated, "t2.png", {"--time", "2"});
    capture(kRobot, "set.png", {"--set", "theta=-90", "--set", "phi=70", "--set", "psi=-100"});
    EXPECT_EQ(readBytes(dir / "t2.png"), readBytes(dir / "set.png"));
    // t = 10 loops to 2; --set psi=0 overrides its track.
    capture(animated, "t10.png", {"--time", "10", "--set", "psi=0"});
    capture(kRobot, "set0.png", {"--set", "theta=-90", "--set", "phi=70", "--set", "psi=0"});
    EXPECT_EQ(readBytes(dir / "t10.png"), readBytes(dir / "set0.png"));
}

}  // namespace vkphong::test
