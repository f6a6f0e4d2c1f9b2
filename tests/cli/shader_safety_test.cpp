// Shader inputs vkphong refuses, end to end (issue 7): `shader check` and
// `capture --frag` exit 2 with one exact message for an include cycle, a file that is
// not a regular file or is over the input limit, and a colour output never written.
#include "cli_fixture.h"

#include <sys/stat.h>

namespace vkphong::test {
namespace {

const std::string kHeader = "#version 460\n#extension GL_GOOGLE_include_directive : require\n";
const std::string kWhite = "layout(location = 0) out vec4 outColor;\nvoid main() { outColor = vec4(1.0); }\n";

class ShaderSafetyCli : public Cli {
protected:
    std::string path(const std::string& name) const { return (dir / name).string(); }
    static RunResult check(const std::string& file, const std::vector<std::string>& env = {}) {
        return vkphong({"shader", "check", file}, env);
    }
    RunResult capture(const std::string& frag, const std::vector<std::string>& env = {}) const {
        const RunResult r =
            vkphong({"capture", kRobot, "-o", path("out.png"), "--frag", frag}, env);
        EXPECT_FALSE(fs::exists(dir / "out.png"));
        return r;
    }
    // Exit 2 from both: `shader check` prints `error` alone, `capture --frag` after
    // "vkphong: error: " (and writes no image).
    void expectRefused(const std::string& frag, const std::string& error) const {
        const RunResult checked = check(frag);
        EXPECT_EQ(checked.status, 2);
        EXPECT_EQ(checked.err, error + "\n");
        const RunResult captured = capture(frag);
        EXPECT_EQ(captured.status, 2);
        EXPECT_EQ(captured.err, "vkphong: error: " + error + "\n");
    }
};

TEST_F(ShaderSafetyCli, includeCycleIsIncludeRecursionWithExitTwo) {
    write("a.glsl", "// a\n#include \"b.glsl\"\n");
    write("b.glsl", "// b\n#include \"a.glsl\"\n");
    const fs::path frag = write("cycle.frag", kHeader + "#include \"a.glsl\"\n" + kWhite);
    expectRefused(frag.string(), path("b.glsl") + ":2: include recursion: " + path("a.glsl") + " -> " +
                                     path("b.glsl") + " -> " + path("a.glsl"));
}

// The shader itself holds #version, so including it is never right: named at once,
// not as glslang's "'#version' : must occur first in shader".
TEST_F(ShaderSafetyCli, aShaderThatIncludesItselfIsIncludeRecursion) {
    const fs::path frag = write("self.frag", kHeader + "#include \"self.frag\"\n" + kWhite);
    expectRefused(frag.string(), frag.string() + ":3: include recursion: " + frag.string() + " includes itself");
    write("back.glsl", "// back\n#include \"loop.frag\"\n");
    const fs::path loop = write("loop.frag", kHeader + "#include \"back.glsl\"\n" + kWhite);
    expectRefused(loop.string(), path("back.glsl") + ":2: include recursion: " + loop.string() + " -> " +
                                     path("back.glsl") + " -> " + loop.string());
}

TEST_F(ShaderSafetyCli, anIncludeThatIncludesItselfIsNamedSo) {
    write("a.glsl", "// a\n#include \"a.glsl\"\n");
    const fs::path frag = write("one.frag", kHeader + "#include \"a.glsl\"\n" + kWhite);
    expectRefused(frag.string(), path("a.glsl") + ":2: include recursion: " + path("a.glsl") + " includes itself");
}

TEST_F(ShaderSafetyCli, guardedIncludeCycleStillPasses) {
    write("a.glsl", "#ifndef A_GLSL\n#define A_GLSL\n#include \"b.glsl\"\n#endif\n");
    write("b.glsl", "#ifndef B_GLSL\n#define B_GLSL\n#include \"a.glsl\"\n#endif\n");
    const RunResult r = check(write("guarded.frag", kHeader + "#include \"a.glsl\"\n" + kWhite).string());
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
}

TEST_F(ShaderSafetyCli, devZeroAsTheShaderIsNotARegularFile) {
    expectRefused("/dev/zero", "/dev/zero: not a regular file (a character device)");
}

TEST_F(ShaderSafetyCli, includeOfDevZeroOrAFifoIsRefusedAtTheIncludeLine) {
    const fs::path zero = write("zero.frag", kHeader + "#include \"/dev/zero\"\n" + kWhite);
    expectRefused(zero.string(), zero.string() + ":3: /dev/zero: not a regular file (a character device)");
    ASSERT_EQ(::mkfifo((dir / "pipe.glsl").c_str(), 0600), 0);  // opening it to read would block
    const fs::path pipe = write("pipe.frag", kHeader + "#include \"pipe.glsl\"\n" + kWhite);
    expectRefused(pipe.string(), pipe.string() + ":3: " + path("pipe.glsl") + ": not a regular file (a FIFO)");
}

TEST_F(ShaderSafetyCli, shaderOverTheInputLimitIsRefused) {
    const fs::path frag = write("big.frag", kHeader + kWhite);
    const std::string size = std::to_string(fs::file_size(frag));
    const RunResult r = check(frag.string(), {"VKPHONG_MAX_INPUT_BYTES=64"});
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, frag.string() + ": " + size +
                         " bytes is over the input size limit of 64 bytes (set VKPHONG_MAX_INPUT_BYTES to raise it)\n");
}

// Not one file's error but the run's: one line, exit 2 (an InputFileError reaching the app).
TEST_F(ShaderSafetyCli, malformedInputLimitIsBadInput) {
    const fs::path frag = write("ok.frag", kHeader + kWhite);
    const std::vector<std::string> env{"VKPHONG_MAX_INPUT_BYTES=lots"};
    for (const RunResult& r : {check(frag.string(), env), capture(frag.string(), env)}) {
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(r.err, "vkphong: error: VKPHONG_MAX_INPUT_BYTES: expected a positive integer (bytes), got \"lots\"\n");
    }
}

const std::string kMustWrite = "location 0 must be written (the host's colour attachment; else it holds undefined values)";

TEST_F(ShaderSafetyCli, fragmentShaderWithNoColourOutputIsRefused) {
    const fs::path frag = write("none.frag", kHeader + "void main() {}\n");
    expectRefused(frag.string(), frag.string() + ": no fragment output at location 0: " + kMustWrite);
}

TEST_F(ShaderSafetyCli, colourOutputNeverWrittenIsRefused) {
    const fs::path frag = write("unwritten.frag", kHeader + "layout(location = 0) out vec4 outColor;\nvoid main() {}\n");
    expectRefused(frag.string(), frag.string() + ": fragment output \"outColor\" is never written: " + kMustWrite);
}

}  // namespace
}  // namespace vkphong::test
