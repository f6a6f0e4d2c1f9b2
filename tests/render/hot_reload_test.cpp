// Hot reload through the renderer's API, no window: rewrite the fragment shader, reload,
// and the pixels change to what the new shader computes; a broken rewrite is refused
// with its error and the last good pipeline keeps drawing.
#include "gpu_environment.h"
#include "scene_text.h"

#include "gpu/glsl_compiler.h"
#include "render/frame.h"
#include "render/shader_files.h"
#include "scene/loader.h"
#include "scene/traverse.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace vkphong::test {
namespace {

namespace fs = std::filesystem;

// A fragment shader that paints `rgb`, taken from an included file.
void writeShader(const fs::path& dir, const std::string& rgb) {
    std::ofstream(dir / "colour.glsl") << "const vec3 kColour = vec3(" << rgb << ");\n";
    std::ofstream(dir / "paint.frag") << "#version 460\n#extension GL_GOOGLE_include_directive : require\n"
                                         "#include \"colour.glsl\"\n"
                                         "layout(location = 0) out vec4 outColor;\n"
                                         "void main() { outColor = vec4(kColour, 1.0); }\n";
}

class HotReload : public TempDirTest {};

glm::ivec3 centre(render::Renderer& renderer, const scene::Scene& s, const scene::DrawList& draws) {
    renderer.render(draws, render::makeFrameUniforms(s, 1.0f, render::ShadingMode::Diffuse));
    const std::span<const uint8_t> rgba = renderer.readback();
    const std::size_t i = (32 * 64 + 32) * 4;
    return {rgba[i], rgba[i + 1], rgba[i + 2]};
}

TEST_F(HotReload, rewrittenShaderChangesThePixelsAndABrokenOneKeepsTheLastGood) {
    SceneText text;
    text.children = node(R"([ { "scale": [2, 2, 2] } ])");
    const scene::Scene s = scene::parseScene(text.json(), "test.json");
    scene::MatrixStack stack;
    const scene::DrawList draws = scene::traverse(s, s.parameterValues(), stack);
    render::RendererConfig config;
    config.extent = {64, 64};
    render::Renderer renderer(device(), config);
    renderer.setScene(s);
    EXPECT_TRUE(near(centre(renderer, s, draws), toUnorm8(phongDiffuse(s.materials[0], s, {0, 0, 1}))));

    writeShader(dir, "0.0, 1.0, 0.0");
    render::ShaderFiles files(gpu::builtinShaderDir() / "phong.vert", dir / "paint.frag");
    ASSERT_EQ(files.reloadInto(renderer, device()), std::nullopt);
    EXPECT_TRUE(near(centre(renderer, s, draws), {0, 255, 0}, 0));
    const auto& deps = files.dependencies();
    EXPECT_NE(std::find(deps.begin(), deps.end(), (dir / "colour.glsl").lexically_normal()), deps.end());

    writeShader(dir, "1.0, 0.0, 0.0");
    ASSERT_EQ(files.reloadInto(renderer, device()), std::nullopt);
    EXPECT_TRUE(near(centre(renderer, s, draws), {255, 0, 0}, 0));

    std::ofstream(dir / "colour.glsl") << "const vec3 kColour = vec3(1.0, 0.0;\n";  // broken
    const std::optional<std::string> error = files.reloadInto(renderer, device());
    ASSERT_TRUE(error.has_value());
    EXPECT_EQ(error->rfind((dir / "colour.glsl").lexically_normal().string() + ":1: ", 0), 0u) << *error;
    EXPECT_TRUE(near(centre(renderer, s, draws), {255, 0, 0}, 0));  // still the last good one
}

}  // namespace
}  // namespace vkphong::test
