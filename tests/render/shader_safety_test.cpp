// What the GLSL compiler refuses to read or pass on (issue 7): include cycles and
// includes nested too deep, inputs that are not regular files or are over the size
// limit, and fragment shaders that leave the colour attachment unwritten. Each is one
// exact "file:line: message" instead of a hang, an endless read or garbage pixels.
#include "gpu_environment.h"

#include "glsl/glsl_compiler.h"
#include "render/shader_files.h"
#include "io/input_file.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sys/stat.h>

namespace vkphong::test {
namespace {

namespace fs = std::filesystem;

const std::string kHeader = "#version 460\n#extension GL_GOOGLE_include_directive : require\n";
const std::string kColor = "layout(location = 0) out vec4 outColor;\n";
const std::string kWhite = "void main() { outColor = vec4(1.0); }\n";

// Sets an environment variable for one test and restores the old value after it.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const std::string& value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        ::setenv(name, value.c_str(), 1);
    }
    ~ScopedEnv() {
        if (old_.empty())
            ::unsetenv(name_);
        else
            ::setenv(name_, old_.c_str(), 1);
    }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

private:
    const char* name_;
    std::string old_;
};

class ShaderSafety : public TempDirTest {
protected:
    fs::path write(const std::string& name, const std::string& text) const {
        std::ofstream(dir / name) << text;
        return dir / name;
    }
    std::string path(const std::string& name) const { return (dir / name).string(); }
    // main.frag: the header, then `include` on line 3, then a colour output and main().
    glsl::CompileResult compileIncluding(const std::string& include) const {
        return render::compileShaderFile(
            write("main.frag", kHeader + "#include \"" + include + "\"\n" + kColor + kWhite));
    }
};

using Errors = std::vector<std::string>;

TEST_F(ShaderSafety, unguardedIncludeCycleIsRefusedAtTheIncludeThatClosesIt) {
    write("a.glsl", "// a\n#include \"b.glsl\"\n");
    write("b.glsl", "// b\n#include \"a.glsl\"\n");
    const glsl::CompileResult result = compileIncluding("a.glsl");
    EXPECT_EQ(result.errors,
              Errors{path("b.glsl") + ":2: include recursion: " + path("a.glsl") + " -> " + path("b.glsl") + " -> " +
                     path("a.glsl")});
    EXPECT_TRUE(result.spirv.empty());
}

// Twice: without the stop after the first error, the copies would double at each level.
TEST_F(ShaderSafety, fileThatIncludesItselfIsRecursionEvenWhenItDoesSoTwice) {
    write("self.glsl", "// self\n#include \"self.glsl\"\n#include \"self.glsl\"\n");
    EXPECT_EQ(compileIncluding("self.glsl").errors,
              Errors{path("self.glsl") + ":2: include recursion: " + path("self.glsl") + " includes itself"});
    // The shader itself is refused at its first inclusion (with or without #version).
    const fs::path root = write("root.frag", "#extension GL_GOOGLE_include_directive : require\n"
                                             "#include \"root.frag\"\n" + kColor + kWhite);
    EXPECT_EQ(render::compileShaderFile(root).errors,
              Errors{root.string() + ":2: include recursion: " + root.string() + " includes itself"});
}

TEST_F(ShaderSafety, guardedIncludeCycleCompiles) {
    write("a.glsl", "#ifndef A_GLSL\n#define A_GLSL\n#include \"b.glsl\"\nfloat a() { return 0.25; }\n#endif\n");
    write("b.glsl", "#ifndef B_GLSL\n#define B_GLSL\n#include \"a.glsl\"\nfloat b() { return 0.5; }\n#endif\n");
    const glsl::CompileResult result = render::compileShaderFile(
        write("main.frag", kHeader + "#include \"a.glsl\"\n" + kColor + "void main() { outColor = vec4(a() + b()); }\n"));
    EXPECT_EQ(result.errors, Errors{});
    EXPECT_FALSE(result.spirv.empty());
}

// d1.glsl includes d2.glsl ... : 32 nested includes pass, the 33rd is refused.
TEST_F(ShaderSafety, includesNestAtMost32Deep) {
    auto name = [](int i) {  // appended: GCC 12 warns falsely (-Wrestrict) on "d" + std::string
        std::string file = "d";
        return file.append(std::to_string(i)).append(".glsl");
    };
    auto chain = [&](int files) {
        for (int i = 1; i < files; ++i) write(name(i), std::string("#include \"").append(name(i + 1)).append("\"\n"));
        write(name(files), "const float kLeaf = 1.0;\n");
    };
    chain(32);
    EXPECT_EQ(compileIncluding("d1.glsl").errors, Errors{});
    chain(33);
    EXPECT_EQ(compileIncluding("d1.glsl").errors, Errors{path("d32.glsl") + ":1: includes nested deeper than 32"});
}

// No cycle and only 13 deep, but each file includes the next twice: 2^13 - 2 includes.
TEST_F(ShaderSafety, anIncludeBombIsStoppedAt4096Includes) {
    auto name = [](int i) {  // appended: GCC 12 warns falsely (-Wrestrict) on "b" + std::string
        std::string file = "b";
        return file.append(std::to_string(i)).append(".glsl");
    };
    for (int i = 1; i < 13; ++i) {
        const std::string next = std::string("#include \"").append(name(i + 1)).append("\"\n");
        write(name(i), next + next);
    }
    write("b13.glsl", "// leaf\n");
    const Errors errors = compileIncluding("b1.glsl").errors;
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_TRUE(errors[0].ends_with(".glsl:2: more than 4096 includes in one compile")) << errors[0];
}

TEST_F(ShaderSafety, shaderFileThatIsADeviceOrAFifoIsRefusedUnread) {
    fs::create_symlink("/dev/zero", dir / "zero.frag");
    EXPECT_EQ(render::compileShaderFile(dir / "zero.frag").errors,
              Errors{path("zero.frag") + ": not a regular file (a character device)"});
    ASSERT_EQ(::mkfifo((dir / "pipe.vert").c_str(), 0600), 0);
    EXPECT_EQ(render::compileShaderFile(dir / "pipe.vert").errors, Errors{path("pipe.vert") + ": not a regular file (a FIFO)"});
}

TEST_F(ShaderSafety, includeThatIsADeviceOrAFifoIsRefusedAtItsIncludeLine) {
    EXPECT_EQ(compileIncluding("/dev/zero").errors,
              Errors{path("main.frag") + ":3: /dev/zero: not a regular file (a character device)"});
    ASSERT_EQ(::mkfifo((dir / "pipe.glsl").c_str(), 0600), 0);
    EXPECT_EQ(compileIncluding("pipe.glsl").errors,
              Errors{path("main.frag") + ":3: " + path("pipe.glsl") + ": not a regular file (a FIFO)"});
}

TEST_F(ShaderSafety, shaderOrIncludeOverTheInputLimitIsRefused) {
    const fs::path main = write("main.frag", kHeader + "#include \"big.glsl\"\n" + kColor + kWhite);
    const std::size_t limit = fs::file_size(main);
    write("big.glsl", "//" + std::string(limit, 'x') + "\n");
    const ScopedEnv env("VKPHONG_MAX_INPUT_BYTES", std::to_string(limit));
    const std::string over = " bytes is over the input size limit of " + std::to_string(limit) +
                             " bytes (set VKPHONG_MAX_INPUT_BYTES to raise it)";
    EXPECT_EQ(render::compileShaderFile(main).errors,
              Errors{main.string() + ":3: " + path("big.glsl") + ": " + std::to_string(limit + 3) + over});
    const fs::path bigger = write("bigger.frag", std::string(limit + 1, '\n'));
    EXPECT_EQ(render::compileShaderFile(bigger).errors,
              Errors{bigger.string() + ": " + std::to_string(limit + 1) + over});
}

TEST_F(ShaderSafety, malformedInputLimitIsTheRunsErrorNotTheFiles) {
    const fs::path main = write("ok.frag", kHeader + kColor + kWhite);
    const ScopedEnv env("VKPHONG_MAX_INPUT_BYTES", "lots");
    EXPECT_THROW(render::compileShaderFile(main), io::InputFileError);
}

const std::string kMustWrite = "location 0 must be written (the host's colour attachment; else it holds undefined values)";

TEST_F(ShaderSafety, fragmentShaderWithoutAColourOutputIsRefused) {
    const fs::path frag = write("none.frag", kHeader + "void main() {}\n");
    EXPECT_EQ(render::compileShaderFile(frag).errors, Errors{frag.string() + ": no fragment output at location 0: " + kMustWrite});
    const fs::path depthOnly = write("depth.frag", kHeader + "void main() { gl_FragDepth = 0.5; }\n");
    EXPECT_EQ(render::compileShaderFile(depthOnly).errors,
              Errors{depthOnly.string() + ": no fragment output at location 0: " + kMustWrite});
}

TEST_F(ShaderSafety, colourOutputDeclaredButNeverWrittenIsRefused) {
    // acos is GLSL.std.450 instruction 17, the id glslang 12 gives outColor here: that
    // literal is not taken for a use of it.
    const fs::path frag = write("unwritten.frag", kHeader + kColor +
                                                      "layout(location = 0) in vec3 p;\n"
                                                      "void main() { vec3 unused = acos(p).zyx; }\n");
    EXPECT_EQ(render::compileShaderFile(frag).errors,
              Errors{frag.string() + ": fragment output \"outColor\" is never written: " + kMustWrite});
}

TEST_F(ShaderSafety, colourWrittenThroughAHelperAnOutParameterOrOneComponentPasses) {
    for (const std::string& body : {std::string("void paint() { outColor = vec4(1.0); }\nvoid main() { paint(); }\n"),
                                    std::string("void set(out vec4 c) { c = vec4(1.0); }\nvoid main() { set(outColor); }\n"),
                                    std::string("void main() { outColor.g = 1.0; }\n"),
                                    std::string("layout(location = 0) in vec3 p;\n"
                                                "void main() { if (p.x > 0.0) outColor = vec4(p, 1.0); }\n")}) {
        const glsl::CompileResult result = render::compileShaderFile(write("ok.frag", kHeader + kColor + body));
        EXPECT_EQ(result.errors, Errors{}) << body;
    }
}

}  // namespace
}  // namespace vkphong::test
