// The runtime compiler (libglslang) uses the build's glslangValidator flags, and
// reports errors as file:line, through includes.
#include "compile_shader.h"
#include "gpu_environment.h"
#include "scene_text.h"

#include "glsl/glsl_compiler.h"
#include "render/shader_files.h"

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace vkphong::test {
namespace {

namespace fs = std::filesystem;

void writeFile(const fs::path& path, const std::string& text) {
    std::ofstream(path) << text;
}

TEST(GlslCompiler, runtimeCompileOfBuiltinShadersEqualsTheBuildOutput) {
    const render::ShaderCode built = render::builtinShaders();
    const auto vert = render::compileShaderFile(glsl::builtinShaderDir() / "phong.vert");
    const auto frag = render::compileShaderFile(glsl::builtinShaderDir() / "phong.frag");
    ASSERT_TRUE(vert.ok()) << vert.errors.front();
    ASSERT_TRUE(frag.ok()) << frag.errors.front();
    EXPECT_EQ(vert.spirv, built.vertex);
    EXPECT_EQ(frag.spirv, built.fragment);
}

TEST(GlslCompiler, errorInAnIncludedFileNamesThatFileAndLine) {
    const fs::path dir = fs::temp_directory_path() / ("vkphong-glsl-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    writeFile(dir / "broken.glsl", "// line 1\nvec3 f() {\n    return undefined_thing;\n}\n");
    writeFile(dir / "main.frag",
              "#version 460\n#extension GL_GOOGLE_include_directive : require\n#include \"broken.glsl\"\n"
              "layout(location = 0) out vec4 c;\nvoid main() { c = vec4(f(), 1.0); }\n");
    const auto result = render::compileShaderFile(dir / "main.frag");
    fs::remove_all(dir);
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.errors.front().rfind((dir / "broken.glsl").string() + ":3: ", 0), 0u) << result.errors.front();
    EXPECT_NE(result.errors.front().find("undefined_thing"), std::string::npos);
}

TEST(GlslCompiler, includesResolveAgainstTheProjectShaderFolder) {
    const fs::path dir = fs::temp_directory_path() / ("vkphong-glsl-inc-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    writeFile(dir / "custom.frag",
              "#version 460\n#extension GL_GOOGLE_include_directive : require\n#include \"shared.h\"\n"
              "#include \"lighting.glsl\"\nlayout(location = 0) out vec4 c;\n"
              "void main() { c = vec4(emissive(materials[draw.material]), 1.0); }\n");
    const auto result = render::compileShaderFile(dir / "custom.frag");
    fs::remove_all(dir);
    ASSERT_TRUE(result.ok()) << result.errors.front();
    EXPECT_EQ(result.dependencies.size(), 3u);  // custom.frag, shared.h, lighting.glsl
}

class CustomShader : public ValidatedTest {};

TEST_F(CustomShader, customFragmentShaderReplacesTheBuiltIn) {
    const fs::path dir = fs::temp_directory_path() / ("vkphong-glsl-custom-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    writeFile(dir / "flat.frag",
              "#version 460\nlayout(location = 0) in vec3 p;\nlayout(location = 1) in vec3 n;\n"
              "layout(location = 0) out vec4 c;\nvoid main() { c = vec4(0.0, 1.0, 0.0, 1.0) + 0.0 * vec4(p + n, 0.0); }\n");
    render::ShaderCode shaders = render::builtinShaders();
    shaders.fragment = compileGlslFileOrThrow(dir / "flat.frag");
    fs::remove_all(dir);
    SceneText text;
    text.children = node(R"([ { "scale": [2, 2, 2] } ])");
    EXPECT_TRUE(near(renderJson(text.json(), {.shaders = shaders}).center(), {0, 255, 0}, 0));
}

}  // namespace
}  // namespace vkphong::test
