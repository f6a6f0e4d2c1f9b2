// The playground's user inputs as the compiler reflects them (src/glsl/user_inputs.h):
// the Params block's members with std140 offsets and the range/default comments, the
// set-2 textures, whether a shader reads the shading mode, interpolation and term, and
// each error a Params block or user set can give. No GPU: compiles only.
#include "shader_test_dir.h"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>

namespace vkphong::test {
namespace {

namespace fs = std::filesystem;

const std::string kVersion = "#version 460\n";
const std::string kColor = "layout(location = 0) out vec4 outColor;\n";

// A Params block with the members `members` (one per line, from line 3 of the file),
// main() reading `reads`.
std::string paramsShader(const std::string& members, const std::string& reads) {
    return kVersion + "layout(set = 2, binding = 0) uniform Params {\n" + members + "} params;\n" + kColor +
           "void main() { outColor = vec4(" + reads + "); }\n";
}

class UserInputs : public ShaderTestDir {
protected:
    // The one error of a shader that must fail, with the spirv it must not have.
    std::vector<std::string> errorsOf(const std::string& text) const {
        const glsl::CompileResult result = compile("bad.frag", text);
        EXPECT_TRUE(result.spirv.empty());
        return result.errors;
    }
    std::string at(int line) const { return (dir / "bad.frag").string() + ":" + std::to_string(line) + ": "; }
    // {readsShading, readsInterpolation, readsTerm} of a shader including shared.h whose
    // main() is `body`.
    std::array<bool, 3> modeReads(const std::string& body) const {
        const glsl::CompileResult result =
            compile("m.frag", kVersion + "#extension GL_GOOGLE_include_directive : require\n#include \"shared.h\"\n" +
                                  kColor + "void main() { " + body + " }\n");
        EXPECT_TRUE(result.ok()) << body << ": " << (result.ok() ? "" : result.errors.front());
        return {result.userInputs.readsShading, result.userInputs.readsInterpolation, result.userInputs.readsTerm};
    }
    static glsl::UserInputs builtin(const std::string& name) {
        const glsl::CompileResult result = render::compileShaderFile(glsl::builtinShaderDir() / name);
        EXPECT_TRUE(result.ok()) << name;
        return result.userInputs;
    }
};

TEST_F(UserInputs, typeNamesAndComponentCounts) {
    using glsl::UserType;
    EXPECT_EQ(glsl::glslName(UserType::Float), "float");
    EXPECT_EQ(glsl::glslName(UserType::Int), "int");
    EXPECT_EQ(glsl::glslName(UserType::Vec3), "vec3");
    EXPECT_EQ(glsl::componentCount(UserType::Int), 1u);
    EXPECT_EQ(glsl::componentCount(UserType::Vec2), 2u);
    EXPECT_EQ(glsl::componentCount(UserType::Vec4), 4u);
}

// std140: a vec3 starts on 16 bytes, a vec2 on 8; the block ends after its last member.
TEST_F(UserInputs, membersInDeclarationOrderWithOffsetsRangesAndDefaults) {
    const glsl::CompileResult result =
        compile("p.frag", paramsShader("    float wobble;  // range 0 2 default 0.5\n"
                                       "    int steps;     // default 3 range 1 8\n"
                                       "    vec3 tint;     // default 1, 0.5, 0\n"
                                       "    vec4 grey;     // default 0.5\n"
                                       "    vec2 shift;    // an author's note: range is not parsed here\n",
                                       "params.tint * params.wobble + float(params.steps), 1.0"));
    ASSERT_TRUE(result.ok()) << result.errors.front();
    const glsl::UserInputs& in = result.userInputs;
    EXPECT_EQ(in.paramsSize, 56u);
    // The reflection's own size of the (used) block, which checkInterface compares.
    ASSERT_FALSE(result.shaderInterface.descriptors.empty());
    EXPECT_EQ(result.shaderInterface.descriptors.back().size, 56u);
    ASSERT_EQ(in.members.size(), 5u);
    const std::string file = (dir / "p.frag").string();
    const struct {
        const char* name;
        glsl::UserType type;
        uint32_t offset;
        bool live;
    } expected[] = {{"wobble", glsl::UserType::Float, 0, true}, {"steps", glsl::UserType::Int, 4, true},
                    {"tint", glsl::UserType::Vec3, 16, true},   {"grey", glsl::UserType::Vec4, 32, false},
                    {"shift", glsl::UserType::Vec2, 48, false}};
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(in.members[i].name, expected[i].name);
        EXPECT_EQ(in.members[i].type, expected[i].type) << expected[i].name;
        EXPECT_EQ(in.members[i].offset, expected[i].offset) << expected[i].name;
        EXPECT_EQ(in.members[i].live, expected[i].live) << expected[i].name;
        EXPECT_EQ(in.members[i].where, file + ":" + std::to_string(3 + i)) << expected[i].name;
    }
    ASSERT_TRUE(in.members[0].range);
    EXPECT_EQ(in.members[0].range->min, 0.0f);
    EXPECT_EQ(in.members[0].range->max, 2.0f);
    EXPECT_EQ(in.members[0].defaultValue, std::vector<float>{0.5f});
    ASSERT_TRUE(in.members[1].range);
    EXPECT_EQ(in.members[1].range->min, 1.0f);
    EXPECT_EQ(in.members[1].range->max, 8.0f);
    EXPECT_EQ(in.members[1].defaultValue, std::vector<float>{3.0f});
    EXPECT_FALSE(in.members[2].range);
    EXPECT_EQ(in.members[2].defaultValue, (std::vector<float>{1.0f, 0.5f, 0.0f}));
    EXPECT_EQ(in.members[3].defaultValue, (std::vector<float>{0.5f, 0.5f, 0.5f, 0.5f}));
    EXPECT_FALSE(in.members[4].range);
    EXPECT_TRUE(in.members[4].defaultValue.empty());
}

// The whole block unused: not in the pipeline, but its members still listed (dead).
TEST_F(UserInputs, anUnusedBlockListsItsMembersAsDead) {
    const glsl::CompileResult result =
        compile("p.frag", paramsShader("    float a;  // range -1 1\n    vec3 b;\n", "1.0"));
    ASSERT_TRUE(result.ok()) << result.errors.front();
    ASSERT_EQ(result.userInputs.members.size(), 2u);
    EXPECT_FALSE(result.userInputs.members[0].live);
    EXPECT_FALSE(result.userInputs.members[1].live);
    EXPECT_EQ(result.userInputs.members[1].offset, 16u);
    EXPECT_EQ(result.userInputs.paramsSize, 28u);
    EXPECT_EQ(result.userInputs.members[0].range->min, -1.0f);
    // glslang's reflection (even with EShReflectionAllBlockVariables) drops the whole block.
    for (const glsl::Descriptor& d : result.shaderInterface.descriptors) EXPECT_NE(d.set, 2u) << d.name;
}

TEST_F(UserInputs, noParamsBlockMeansSizeZero) {
    const glsl::CompileResult result = compile("p.frag", kVersion + kColor + "void main() { outColor = vec4(1); }\n");
    ASSERT_TRUE(result.ok());
    EXPECT_EQ(result.userInputs.paramsSize, 0u);
    EXPECT_TRUE(result.userInputs.members.empty());
    EXPECT_TRUE(result.userInputs.samplers.empty());
}

TEST_F(UserInputs, theCommentOfAMemberDeclaredInAnIncludedFile) {
    write("params.glsl", "layout(set = 2, binding = 0) uniform Params {\n"
                         "    float gain;  // range 0 4 default 2\n"
                         "} params;\n");
    const glsl::CompileResult result =
        compile("p.frag", kVersion + "#extension GL_GOOGLE_include_directive : require\n#include \"params.glsl\"\n" +
                              kColor + "void main() { outColor = vec4(params.gain); }\n");
    ASSERT_TRUE(result.ok()) << result.errors.front();
    ASSERT_EQ(result.userInputs.members.size(), 1u);
    const glsl::UserMember& gain = result.userInputs.members[0];
    EXPECT_EQ(gain.where, (dir / "params.glsl").string() + ":2");
    EXPECT_TRUE(gain.live);
    ASSERT_TRUE(gain.range);
    EXPECT_EQ(gain.range->max, 4.0f);
    EXPECT_EQ(gain.defaultValue, std::vector<float>{2.0f});
}

TEST_F(UserInputs, samplersInTheUserSetThatMainUses) {
    const glsl::CompileResult result =
        compile("s.frag", kVersion + "layout(set = 2, binding = 3) uniform sampler2D noise;\n"
                                     "layout(set = 2, binding = 5) uniform sampler2D unused;\n" +
                              kColor + "void main() { outColor = texture(noise, vec2(0.5)); }\n");
    ASSERT_TRUE(result.ok()) << result.errors.front();
    ASSERT_EQ(result.userInputs.samplers.size(), 1u);
    EXPECT_EQ(result.userInputs.samplers[0].name, "noise");
    EXPECT_EQ(result.userInputs.samplers[0].binding, 3u);
    EXPECT_EQ(result.userInputs.samplers[0].where, (dir / "s.frag").string() + ":2");
}

TEST_F(UserInputs, aMemberTypeOutsideTheList) {
    EXPECT_EQ(errorsOf(paramsShader("    float a;\n    mat4 m;\n", "params.a")),
              std::vector<std::string>{at(4) + "Params member \"m\" is mat4: the Params block takes float, int, vec2, "
                                               "vec3 or vec4"});
}

TEST_F(UserInputs, aBadCommentSaysWhichWordWasExpected) {
    EXPECT_EQ(errorsOf(paramsShader("    float a;  // range 0 2 step 1\n", "params.a")),
              std::vector<std::string>{at(3) + "Params member \"a\": expected 'range' or 'default' in the comment, "
                                               "found 'step'"});
    EXPECT_EQ(errorsOf(paramsShader("    float a;  // range 0\n", "params.a")),
              std::vector<std::string>{at(3) + "Params member \"a\": expected a number after 'range' (range MIN MAX), "
                                               "found the end of the comment"});
    EXPECT_EQ(errorsOf(paramsShader("    int a;  // default 0.5\n", "params.a")),
              std::vector<std::string>{at(3) + "Params member \"a\": expected an integer (the member is an int) after "
                                               "'default', found '0.5'"});
    EXPECT_EQ(errorsOf(paramsShader("    vec3 a;  // default 1,2\n", "params.a, 1.0")),
              std::vector<std::string>{at(3) + "Params member \"a\": default 1,2 has 2 numbers, a vec3 takes 1 or 3"});
    EXPECT_EQ(errorsOf(paramsShader("    float a;  // default 1 default 2\n", "params.a")),
              std::vector<std::string>{at(3) + "Params member \"a\": 'default' appears twice"});
}

TEST_F(UserInputs, minAboveMaxAndADefaultOutsideTheRange) {
    EXPECT_EQ(errorsOf(paramsShader("    float a;  // range 2 0\n", "params.a")),
              std::vector<std::string>{at(3) + "Params member \"a\": range 2 0: MIN is greater than MAX"});
    EXPECT_EQ(errorsOf(paramsShader("    vec2 a;  // default 0.5,3 range 0 2\n", "params.a, 0.0, 1.0")),
              std::vector<std::string>{at(3) + "Params member \"a\": default 0.5,3 is outside the range 0 2"});
}

// checkInterface says it for a used block; this check for an unused one, and once only.
TEST_F(UserInputs, aParamsBlockThatIsABufferOrElsewhere) {
    const std::string buffer = kVersion + "layout(set = 2, binding = 0) buffer Params {\n    float a;\n} params;\n" +
                               kColor + "void main() { outColor = vec4(1); }\n";
    EXPECT_EQ(errorsOf(buffer),
              std::vector<std::string>{at(3) + "buffer block Params at set 2 binding 0: the user set takes "
                                               "`layout(set = 2, binding = 0) uniform Params { ... } params;` and "
                                               "sampler2D textures at bindings 1 and up"});
    std::string usedBuffer = buffer;
    usedBuffer.replace(usedBuffer.find("vec4(1)"), 7, "vec4(params.a)");
    const std::vector<std::string> errors = errorsOf(usedBuffer);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].find("is a storage buffer \"Params\", the host binds a uniform buffer"), std::string::npos)
        << errors[0];
    // At the frame's slot the host's check sees a uniform buffer that fits: this one names it.
    const std::string misplaced = kVersion + "layout(set = 0, binding = 0) uniform Params {\n    float a;\n} params;\n" +
                                  kColor + "void main() { outColor = vec4(params.a); }\n";
    EXPECT_EQ(errorsOf(misplaced),
              std::vector<std::string>{at(3) + "uniform block Params at set 0 binding 0: the user set takes "
                                               "`layout(set = 2, binding = 0) uniform Params { ... } params;` and "
                                               "sampler2D textures at bindings 1 and up"});
}

TEST_F(UserInputs, aUserTextureThatIsNotASampler2D) {
    const std::vector<std::string> errors = errorsOf(kVersion + "layout(set = 2, binding = 2) uniform sampler3D vol;\n" +
                                                     kColor + "void main() { outColor = texture(vol, vec3(0.5)); }\n");
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0], at(2) + "sampler3D \"vol\" at set 2 binding 2: the user set takes `layout(set = 2, binding "
                                 "= 0) uniform Params { ... } params;` and sampler2D textures at bindings 1 and up");
}

// The generic check refuses a used block over VKPHONG_MAX_PARAMS_BYTES (256); alone.
TEST_F(UserInputs, aParamsBlockOverTheHostsSizeIsOneError) {
    const std::vector<std::string> errors = errorsOf(paramsShader("    vec4 a[17];\n", "params.a[0]"));
    ASSERT_EQ(errors.size(), 2u) << "the size, and the type";
    EXPECT_NE(errors[0].find("is 272 bytes, the host's Params is 256"), std::string::npos) << errors[0];
    EXPECT_EQ(errors[1], at(3) + "Params member \"a\" is vec4[17]: the Params block takes float, int, vec2, vec3 or vec4");
}

TEST_F(UserInputs, theBuiltInFragmentShaderReadsEveryModeTheTemplateNone) {
    const glsl::UserInputs phong = builtin("phong.frag");
    EXPECT_TRUE(phong.readsShading);
    EXPECT_TRUE(phong.readsInterpolation);
    EXPECT_TRUE(phong.readsTerm);
    const glsl::UserInputs templ = builtin("template.frag");
    EXPECT_FALSE(templ.readsShading);
    EXPECT_FALSE(templ.readsInterpolation);
    EXPECT_FALSE(templ.readsTerm);
}

TEST_F(UserInputs, aShaderThatReadsOnlyTheTerm) {
    using Reads = std::array<bool, 3>;
    EXPECT_EQ(modeReads("outColor = vec4(TERM == TERM_DIFFUSE ? 1.0 : 0.0);"), (Reads{false, false, true}));
    // frame.counts: x is the light count (no mode), y the shading mode, z the interpolation, w the term.
    EXPECT_EQ(modeReads("outColor = vec4(float(frame.counts.x), float(frame.counts.w), 0, 1);"),
              (Reads{false, false, true}));
    EXPECT_EQ(modeReads("outColor = vec4(vec2(frame.counts.xz), 0, 1);"), (Reads{false, true, false}));
    EXPECT_EQ(modeReads("outColor = vec4(float(frame.counts[1]));"), (Reads{true, false, false}));
    // The whole vector copied: any component may be read later, so all count.
    EXPECT_EQ(modeReads("uvec4 c = frame.counts; outColor = vec4(float(c.x));"), (Reads{true, true, true}));
}

}  // namespace
}  // namespace vkphong::test
