// Interface checks by glslang's reflection: a shader that disagrees with the host
// (shaders/shared.h) is refused with an error naming the member or binding and both
// sides, before Vulkan sees it. Most tests need no GPU; the last renders the templates.
#include "compile_shader.h"
#include "gpu_environment.h"
#include "scene_text.h"
#include "shader_test_dir.h"

#include "glsl/glsl_compiler.h"
#include "render/shader_files.h"
#include "shader_interface_table.h"

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace vkphong::test {
namespace {

namespace fs = std::filesystem;

const std::string kHeader = "#version 460\n#extension GL_GOOGLE_include_directive : require\n";
const std::string kColor = "layout(location = 0) out vec4 outColor;\n";

std::string allErrors(const glsl::CompileResult& result) {
    std::string all;
    for (const std::string& e : result.errors) all += e + "\n";
    return all.empty() ? "(no errors)" : all;
}

// Passes when exactly one error contains `needle`.
::testing::AssertionResult hasError(const glsl::CompileResult& result, const std::string& needle) {
    int found = 0;
    for (const std::string& e : result.errors) found += e.find(needle) != std::string::npos;
    if (found == 1) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << found << " errors contain \"" << needle << "\"; errors:\n"
                                         << allErrors(result);
}

class ShaderInterface : public ShaderTestDir {
protected:
    static glsl::CompileResult builtin(const std::string& name) {
        return render::compileShaderFile(glsl::builtinShaderDir() / name);
    }
};

TEST_F(ShaderInterface, builtInShadersAndTemplatesPassTheirOwnCheck) {
    for (const char* name : {"phong.vert", "phong.frag", "template.vert", "template.frag"}) {
        const glsl::CompileResult result = builtin(name);
        EXPECT_TRUE(result.ok()) << name << ":\n" << allErrors(result);
        EXPECT_FALSE(result.spirv.empty()) << name;
    }
    const auto vert = builtin("phong.vert"), frag = builtin("phong.frag");
    const auto templateVert = builtin("template.vert"), templateFrag = builtin("template.frag");
    EXPECT_EQ(glsl::checkVaryings("phong.frag", frag.shaderInterface, "phong.vert", vert.shaderInterface),
              std::vector<std::string>{});
    EXPECT_EQ(glsl::checkVaryings("template.frag", templateFrag.shaderInterface, "template.vert",
                                 templateVert.shaderInterface),
              std::vector<std::string>{});
    // A template fragment shader also runs after the built-in vertex shader.
    EXPECT_EQ(glsl::checkVaryings("template.frag", templateFrag.shaderInterface, "phong.vert", vert.shaderInterface),
              std::vector<std::string>{});
}

// What glslang 12's reflection reports for the built-in vertex shader: the push-constant
// block is a uniform block marked push_constant, sized to the end of its last member.
TEST_F(ShaderInterface, reflectionOfTheBuiltInVertexShaderMatchesSharedH) {
    const glsl::ShaderInterface iface = builtin("phong.vert").shaderInterface;
    EXPECT_EQ(iface.pushBlock, "DrawPush");
    EXPECT_EQ(iface.pushSize, 124u);
    ASSERT_EQ(iface.push.size(), 5u);
    EXPECT_EQ(iface.push[0].name, "model");
    EXPECT_EQ(iface.push[0].offset, 0u);
    EXPECT_EQ(iface.push[0].type, "mat4");
    EXPECT_EQ(iface.push[1].name, "normalMatrix");
    EXPECT_EQ(iface.push[1].offset, 64u);
    EXPECT_EQ(iface.push[1].type, "mat3");
    EXPECT_EQ(iface.push[2].name, "material");
    EXPECT_EQ(iface.push[2].offset, 112u);
    EXPECT_EQ(iface.push[2].type, "uint");
    EXPECT_NE(iface.push[2].where.find("shared.h:"), std::string::npos) << iface.push[2].where;
    EXPECT_EQ(iface.push[3].name, "twoSided");
    EXPECT_EQ(iface.push[3].offset, 116u);
    EXPECT_EQ(iface.push[4].name, "drawIndex");
    EXPECT_EQ(iface.push[4].offset, 120u);

    ASSERT_EQ(iface.descriptors.size(), 2u);
    EXPECT_EQ(iface.descriptors[0].name, "Frame");
    EXPECT_EQ(iface.descriptors[0].type, glsl::DescriptorType::UniformBuffer);
    EXPECT_EQ(iface.descriptors[0].binding, 0u);
    EXPECT_EQ(iface.descriptors[0].size, 720u);
    EXPECT_EQ(iface.descriptors[1].name, "Materials");
    EXPECT_EQ(iface.descriptors[1].type, glsl::DescriptorType::StorageBuffer);
    EXPECT_EQ(iface.descriptors[1].binding, 1u);
    ASSERT_EQ(iface.descriptors[1].members.size(), 1u);
    EXPECT_EQ(iface.descriptors[1].members[0].name, "materials");
    EXPECT_EQ(iface.descriptors[1].members[0].arrayStride, 64u);

    ASSERT_EQ(iface.inputs.size(), 6u);  // gl_VertexIndex and friends are left out
    EXPECT_EQ(iface.inputs[0].name, "inPosition");
    EXPECT_EQ(iface.inputs[0].type, "vec3");
    EXPECT_EQ(iface.inputs[1].location, 1u);
    EXPECT_EQ(iface.inputs[2].name, "inTexcoord");
    EXPECT_EQ(iface.inputs[2].type, "vec2");
    EXPECT_EQ(iface.inputs[3].location, 3u);
    EXPECT_EQ(iface.inputs[3].type, "vec4");  // RGBA
    EXPECT_EQ(iface.inputs[4].name, "inTangent");
    EXPECT_EQ(iface.inputs[5].name, "inTexcoord1");
    const auto material = std::find_if(iface.outputs.begin(), iface.outputs.end(),
                                       [](const glsl::StageVariable& v) { return v.name == "material"; });
    ASSERT_NE(material, iface.outputs.end());
    EXPECT_EQ(material->type, "GpuMaterial");
    EXPECT_EQ(material->locations, 4u);
}

TEST_F(ShaderInterface, hostSideComesFromSharedHsCppTypes) {
    const glsl::ShaderInterface& host = render::hostInterface();
    EXPECT_EQ(host.pushSize, 128u);
    ASSERT_EQ(host.push.size(), 5u);
    EXPECT_EQ(host.push[2].offset, 112u);
    EXPECT_EQ(host.push[3].offset, 116u);
    EXPECT_EQ(host.push[4].offset, 120u);
    ASSERT_EQ(host.descriptors.size(), 3u + 5u + 1u + 8u + 2u)
        << "the scene's buffers, its 5 maps, Params, 8 user textures, the post pass's";
    EXPECT_EQ(host.descriptors[2].members.at(0).arrayStride, 192u);  // GpuMaterialMaps
    EXPECT_EQ(host.descriptors[3].set, 1u);
    EXPECT_EQ(host.descriptors[3].binding, 0u);
    EXPECT_EQ(host.descriptors[3].type, glsl::DescriptorType::CombinedImageSampler);
    EXPECT_EQ(host.descriptors[7].binding, 4u);
    EXPECT_EQ(host.descriptors[0].size, 720u);
    EXPECT_EQ(host.descriptors[1].members.at(0).arrayStride, 64u);
}

TEST_F(ShaderInterface, pushMemberAtAnotherOffsetIsRefusedNamingItAndBothOffsets) {
    const auto result = compile("custom.frag", kHeader + kColor +
                                                   "layout(push_constant) uniform P {\n"
                                                   "    mat4 model;\n"
                                                   "    uint material;\n"
                                                   "} p;\n"
                                                   "void main() { outColor = vec4(float(p.material)); }\n");
    ASSERT_FALSE(result.ok());
    EXPECT_TRUE(result.spirv.empty());
    ASSERT_EQ(result.errors.size(), 1u) << allErrors(result);
    // The member's own line: where an editor should jump.
    EXPECT_EQ(result.errors[0], (dir / "custom.frag").string() +
                                    ":6: push constant member \"material\" is at offset 64, the host puts it at 112");
}

TEST_F(ShaderInterface, pushBlockOver128BytesIsRefused) {
    const auto result = compile("big.vert", kHeader +
                                                "layout(push_constant) uniform Big {\n"
                                                "    mat4 model; mat3 normalMatrix; uint material; vec4 extra[2];\n"
                                                "};\n"
                                                "void main() { gl_Position = model * extra[1]; }\n");
    EXPECT_TRUE(hasError(result, (dir / "big.vert").string() +
                                     ": push constant block \"Big\" is 160 bytes, the host's DrawPush range is 128"));
    EXPECT_TRUE(hasError(result, "push constant member \"extra\" (vec4[2] at offset 128) does not exist on the host"));
}

TEST_F(ShaderInterface, pushMemberTheHostDoesNotHaveIsRefusedListingTheHostMembers) {
    const auto result = compile("extra.frag", kHeader + kColor +
                                                  "layout(push_constant) uniform P {\n"
                                                  "    layout(offset = 112) uint material;\n"
                                                  "    layout(offset = 124) uint flags;\n"
                                                  "};\n"
                                                  "void main() { outColor = vec4(float(material + flags)); }\n");
    ASSERT_EQ(result.errors.size(), 1u) << allErrors(result);
    EXPECT_EQ(result.errors[0], (dir / "extra.frag").string() +
                                    ":6: push constant member \"flags\" (uint at offset 124) does not exist on the host "
                                    "(host: model at 0 mat4, normalMatrix at 64 mat3, material at 112 uint, twoSided at "
                                    "116 uint, drawIndex at 120 uint)");
}

TEST_F(ShaderInterface, pushMemberOfAnotherTypeOrRowMajorIsRefused) {
    const auto result = compile("types.vert", kHeader +
                                                  "layout(push_constant) uniform P {\n"
                                                  "    layout(row_major) mat4 model;\n"
                                                  "    layout(offset = 112) int material;\n"
                                                  "} p;\n"
                                                  "void main() { gl_Position = p.model[p.material]; }\n");
    EXPECT_TRUE(hasError(result, "push constant member \"material\" is int, the host's is uint"));
    EXPECT_TRUE(hasError(result, "push constant member \"model\" is row_major, the host writes column-major"));
}

TEST_F(ShaderInterface, storageBufferWhereTheHostBindsAUniformBufferIsRefusedNamingBoth) {
    const auto result = compile("ssbo.frag", kHeader + kColor +
                                                 "layout(set = 0, binding = 0) readonly buffer Lights { vec4 x; } b;\n"
                                                 "void main() { outColor = b.x; }\n");
    ASSERT_EQ(result.errors.size(), 1u) << allErrors(result);
    EXPECT_EQ(result.errors[0], (dir / "ssbo.frag").string() +
                                    ": descriptor set 0 binding 0 is a storage buffer \"Lights\", the host binds a "
                                    "uniform buffer (Frame) there");
}

TEST_F(ShaderInterface, samplerAtABindingTheHostDoesNotHaveIsRefused) {
    const auto result = compile("tex.frag", kHeader + kColor +
                                                "layout(set = 0, binding = 3) uniform sampler2D tex;\n"
                                                "void main() { outColor = texture(tex, vec2(0.5)); }\n");
    ASSERT_EQ(result.errors.size(), 1u) << allErrors(result);
    EXPECT_EQ(result.errors[0], (dir / "tex.frag").string() +
                                    ": descriptor set 0 binding 3 (combined image sampler \"tex\") does not exist on "
                                    "the host (host: set 0 binding 0 uniform buffer Frame, set 0 binding 1 storage "
                                    "buffer Materials, set 0 binding 2 storage buffer MaterialMaps, set 1 binding 0 "
                                    "combined image sampler baseColorTexture, set 1 binding 1 combined image sampler "
                                    "emissiveTexture, set 1 binding 2 combined image sampler occlusionTexture, set 1 "
                                    "binding 3 combined image sampler normalTexture, set 1 binding 4 combined image "
                                    "sampler metallicRoughnessTexture, set 2 binding 0 "
                                    "uniform buffer Params, set 2 bindings 1-8 combined image sampler (the shader's "
                                    "name), set 3 binding 0 combined image sampler postColor, set 3 binding 1 "
                                    "combined image sampler postDepth)");
}

TEST_F(ShaderInterface, otherSetsArraysOversizedBlocksAndWrongStridesAreRefused) {
    const auto result = compile("many.frag", kHeader + kColor +
                                                 "layout(set = 4, binding = 0) uniform U { vec4 x; } u;\n"
                                                 "layout(set = 0, binding = 0) uniform F { vec4 a[46]; } f;\n"
                                                 "struct M { vec4 kd; };\n"
                                                 "layout(set = 0, binding = 1) readonly buffer Materials { M m[]; };\n"
                                                 "void main() { outColor = u.x + f.a[43] + m[0].kd; }\n");
    EXPECT_TRUE(hasError(result, "descriptor set 4 binding 0 (uniform buffer \"U\") does not exist on the host"));
    EXPECT_TRUE(hasError(result, "uniform buffer \"F\" (set 0 binding 0) is 736 bytes, the host's Frame is 720"));
    EXPECT_TRUE(hasError(result, "storage buffer \"Materials\" (set 0 binding 1) member \"m\" has a 16-byte stride, "
                                 "the host's Materials buffer is one array \"materials\" of 64-byte elements"));

    const auto arrayed = compile("arrayed.frag", kHeader + kColor +
                                                     "layout(set = 0, binding = 0) uniform F { vec4 a; } f[2];\n"
                                                     "void main() { outColor = f[1].a; }\n");
    EXPECT_TRUE(hasError(arrayed, "descriptor set 0 binding 0 (uniform buffer \"F\") is an array of 2, the host "
                                  "binds one uniform buffer (Frame)"));
}

TEST_F(ShaderInterface, vertexInputTheHostDoesNotProvideIsRefused) {
    const auto result = compile("uv.vert", kHeader +
                                               "layout(location = 0) in vec3 inPosition;\n"
                                               "layout(location = 6) in vec2 uv;\n"
                                               "void main() { gl_Position = vec4(inPosition + vec3(uv, 0.0), 1.0); }\n");
    ASSERT_EQ(result.errors.size(), 1u) << allErrors(result);
    EXPECT_EQ(result.errors[0], (dir / "uv.vert").string() +
                                    ": vertex input \"uv\" at location 6 does not exist (host: location 0 vec3 "
                                    "position, location 1 vec3 normal, location 2 vec2 texcoord, location 3 vec4 color, "
                                    "location 4 vec4 tangent, location 5 vec2 texcoord1)");
}

TEST_F(ShaderInterface, vertexInputsReadAsFloatVectorsPassAndIntegersAreRefused) {
    const auto vec4Position = compile("w.vert", kHeader +
                                                    "layout(location = 0) in vec4 inPosition;  // w reads as 1\n"
                                                    "void main() { gl_Position = inPosition; }\n");
    EXPECT_TRUE(vec4Position.ok()) << allErrors(vec4Position);
    const auto integer = compile("i.vert", kHeader +
                                               "layout(location = 1) in ivec3 inNormal;\n"
                                               "void main() { gl_Position = vec4(inNormal, 1.0); }\n");
    EXPECT_TRUE(hasError(integer, "vertex input \"inNormal\" at location 1 is ivec3, the host provides vec3 normal"));
}

TEST_F(ShaderInterface, colourOutputsOtherThanAFloatVectorAtLocationZeroAreRefused) {
    const auto result = compile("out.frag", kHeader +
                                                "layout(location = 0) out ivec4 outColor;\n"
                                                "layout(location = 1) out vec4 extra;\n"
                                                "void main() { outColor = ivec4(1); extra = vec4(1.0); }\n");
    EXPECT_TRUE(hasError(result, "fragment output \"outColor\" is ivec4, the host's colour attachment"));
    EXPECT_TRUE(hasError(result, "fragment output \"extra\" at location 1 has no colour attachment"));
}

TEST_F(ShaderInterface, shaderUsingASubsetOfTheHostInterfacePasses) {
    // Only the frame uniforms, through shared.h; no push constants, no materials.
    const auto viaShared = compile("ambient.frag", kHeader + "#include \"shared.h\"\n" + kColor +
                                                       "void main() { outColor = vec4(frame.ambient.rgb, 1.0); }\n");
    EXPECT_TRUE(viaShared.ok()) << allErrors(viaShared);
    EXPECT_TRUE(viaShared.shaderInterface.pushBlock.empty());  // declared by shared.h, unused
    EXPECT_EQ(viaShared.shaderInterface.descriptors.size(), 1u);
    // Its own, shorter declarations of the host's blocks.
    const auto own = compile("own.vert", kHeader +
                                             "layout(push_constant) uniform Draw { mat4 model; } draw;\n"
                                             "layout(set = 0, binding = 0) uniform Frame { mat4 view; mat4 projection; };\n"
                                             "layout(location = 0) in vec3 p;\n"
                                             "void main() { gl_Position = projection * view * draw.model * vec4(p, 1.0); }\n");
    EXPECT_TRUE(own.ok()) << allErrors(own);
}

TEST_F(ShaderInterface, errorInAnIncludedFileNamesThatFileAndLineAndComesFirst) {
    write("terms.glsl", "// line 1\nvec3 term() {\n    return undefinedThing;\n}\n");
    const auto result =
        compile("main.frag", kHeader + "#include \"terms.glsl\"\n" + kColor + "void main() { outColor = vec4(term(), 1.0); }\n");
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.errors.front().rfind((dir / "terms.glsl").string() + ":3: ", 0), 0u) << allErrors(result);
    EXPECT_NE(result.errors.front().find("undefinedThing"), std::string::npos);
    for (const std::string& e : result.errors) EXPECT_EQ(e.find("compilation terminated"), std::string::npos) << e;
}

TEST_F(ShaderInterface, errorsWithoutALineStillNameTheFile) {
    const auto noMain = compile("nomain.frag", kHeader + kColor);
    ASSERT_FALSE(noMain.ok());
    EXPECT_EQ(noMain.errors.front().rfind((dir / "nomain.frag").string() + ": ", 0), 0u) << allErrors(noMain);
    EXPECT_NE(noMain.errors.front().find("entry point"), std::string::npos) << allErrors(noMain);

    const auto missing = render::compileShaderFile(dir / "missing.frag");
    ASSERT_EQ(missing.errors.size(), 1u);
    EXPECT_EQ(missing.errors[0], (dir / "missing.frag").string() + ": No such file or directory");
}

TEST_F(ShaderInterface, fragmentInputsMustBeWrittenByTheVertexShader) {
    const auto vert = builtin("phong.vert");
    const auto frag = compile("v.frag", kHeader + kColor +
                                            "layout(location = 1) in vec4 worldNormal;\n"
                                            "layout(location = 12) in vec3 tangent;\n"
                                            "void main() { outColor = worldNormal + vec4(tangent, 0.0); }\n");
    ASSERT_TRUE(frag.ok()) << allErrors(frag);  // the host's interface is fine
    const std::vector<std::string> errors =
        glsl::checkVaryings(dir / "v.frag", frag.shaderInterface, "phong.vert", vert.shaderInterface);
    ASSERT_EQ(errors.size(), 2u);
    EXPECT_EQ(errors[0], (dir / "v.frag").string() +
                             ": fragment input \"worldNormal\" at location 1 is vec4, phong.vert writes vec3 "
                             "worldNormal there");
    EXPECT_EQ(errors[1].rfind((dir / "v.frag").string() +
                                  ": fragment input \"tangent\" at location 12 is not written by phong.vert (it writes "
                                  "location 0 vec3 worldPosition, location 1 vec3 worldNormal, locations 2-5 "
                                  "GpuMaterial material",
                              0),
              0u)
        << errors[1];
}

TEST_F(ShaderInterface, refusedShaderThrowsShaderErrorWithTheMessage) {
    const fs::path file = write("tex.frag", kHeader + kColor +
                                                "layout(set = 0, binding = 3) uniform sampler2D tex;\n"
                                                "void main() { outColor = texture(tex, vec2(0.5)); }\n");
    try {
        compileGlslFileOrThrow(file);
        FAIL() << "no ShaderError";
    } catch (const glsl::ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find("binding 2"), std::string::npos) << e.what();
    }
}

// The templates are complete: they render, and what they render is the built-in
// shaders' diffuse image.
TEST_F(ShaderInterface, templatesRenderTheBuiltInDiffuseImage) {
    SceneText text;
    text.lights += R"(, { "type": "directional", "to_light": [0.6, 0.8, 0], "intensity": [0.3, 0.3, 0.6] })";
    text.children = node(R"([ { "rotate": { "angle": 30, "axis": [1, 1, 0] } }, { "scale": [2, 1.5, 1] } ])");
    RenderRequest templates;
    templates.shaders = {compileGlslFileOrThrow(glsl::builtinShaderDir() / "template.vert"),
                         compileGlslFileOrThrow(glsl::builtinShaderDir() / "template.frag")};
    // What template.vert reads, as the command line's reflection gives it: fed no other attribute.
    templates.shaders.vertexInputs = std::vector<uint32_t>{LOCATION_POSITION, LOCATION_NORMAL, LOCATION_TEXCOORD,
                                                           LOCATION_COLOR};
    const Pixels expected = renderJson(text.json());  // built-in, diffuse
    const Pixels actual = renderJson(text.json(), templates);
    EXPECT_NE(expected.center(), glm::ivec3(28, 51, 107));  // the box covers the centre
    EXPECT_EQ(actual.rgba, expected.rgba);
}

}  // namespace
}  // namespace vkphong::test
