// Hot reload through the renderer's API, no window: rewrite the fragment shader, reload,
// and the pixels change to what the new shader computes; a broken rewrite (an error, an
// include cycle) is refused with its error and the last good pipeline keeps drawing.
// What to watch is what the last compile read.
#include "gpu_environment.h"
#include "scene_text.h"

#include "glsl/glsl_compiler.h"
#include "render/capture.h"
#include "render/frame.h"
#include "render/shader_files.h"
#include "scenefile/loader.h"
#include "scene/traverse.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sys/stat.h>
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

// A box filling the centre of a 64 x 64 renderer, drawn with the built-in shaders until
// a test reloads others.
class HotReload : public TempDirTest {
protected:
    void SetUp() override {
        TempDirTest::SetUp();
        SceneText text;
        text.children = node(R"([ { "scale": [2, 2, 2] } ])");
        scene_ = scenefile::parseScene(text.json(), "test.json");
        scene::MatrixStack stack;
        draws_ = scene::traverse(scene_, scene_.parameterValues(), stack);
        render::RendererConfig config;
        config.extent = {64, 64};
        renderer_ = std::make_unique<render::Renderer>(device(), config);
        renderer_->setScene(scene_);
        capture_ = std::make_unique<render::Capture>(device());
    }
    void TearDown() override {
        capture_.reset();
        renderer_.reset();
        TempDirTest::TearDown();
    }

    glm::ivec3 centre() {
        capture_->render(*renderer_, draws_, render::prepareFrame(scene_, scene::filePose(scene_), 1.0f, render::ShadingMode::Diffuse).uniforms);
        const std::span<const uint8_t> rgba = capture_->readback(*renderer_);
        const std::size_t i = (32 * 64 + 32) * 4;
        return {rgba[i], rgba[i + 1], rgba[i + 2]};
    }
    // As the viewer reloads: compile and check, then wait for the device and swap in.
    std::optional<std::string> reload(render::ShaderFiles& files) {
        render::ShaderFiles::Compiled compiled = files.compile();
        if (!compiled.errors.empty()) return compiled.errors;
        device().waitIdle();
        renderer_->setShaders(compiled.code);
        return std::nullopt;
    }
    bool watches(const render::ShaderFiles& files, const fs::path& path) const {
        const auto& deps = files.dependencies();
        return std::find(deps.begin(), deps.end(), path.lexically_normal()) != deps.end();
    }

    scene::Scene scene_;
    scene::DrawList draws_;
    std::unique_ptr<render::Renderer> renderer_;
    std::unique_ptr<render::Capture> capture_;
};

TEST_F(HotReload, rewrittenShaderChangesThePixelsAndABrokenOneKeepsTheLastGood) {
    EXPECT_TRUE(near(centre(), toUnorm8(phongDiffuse(scene_.materials[0], scene_, {0, 0, 1}))));

    writeShader(dir, "0.0, 1.0, 0.0");
    render::ShaderFiles files(glsl::builtinShaderDir() / "phong.vert", dir / "paint.frag");
    ASSERT_EQ(reload(files), std::nullopt);
    EXPECT_TRUE(near(centre(), {0, 255, 0}, 0));
    EXPECT_TRUE(watches(files, dir / "colour.glsl"));

    writeShader(dir, "1.0, 0.0, 0.0");
    ASSERT_EQ(reload(files), std::nullopt);
    EXPECT_TRUE(near(centre(), {255, 0, 0}, 0));

    std::ofstream(dir / "colour.glsl") << "const vec3 kColour = vec3(1.0, 0.0;\n";  // broken
    const std::optional<std::string> error = reload(files);
    ASSERT_TRUE(error.has_value());
    EXPECT_EQ(error->rfind((dir / "colour.glsl").lexically_normal().string() + ":1: ", 0), 0u) << *error;
    EXPECT_TRUE(near(centre(), {255, 0, 0}, 0));  // still the last good one
}

// An edit that makes the include an unguarded cycle used to loop until memory ran out.
TEST_F(HotReload, includeRecursionIsRefusedAndTheLastGoodPipelineKeepsDrawing) {
    writeShader(dir, "0.0, 1.0, 0.0");
    render::ShaderFiles files(glsl::builtinShaderDir() / "phong.vert", dir / "paint.frag");
    ASSERT_EQ(reload(files), std::nullopt);

    std::ofstream(dir / "colour.glsl") << "#include \"more.glsl\"\n";
    std::ofstream(dir / "more.glsl") << "// more\n#include \"colour.glsl\"\n";
    const std::string colour = (dir / "colour.glsl").string(), more = (dir / "more.glsl").string();
    EXPECT_EQ(reload(files), more + ":2: include recursion: " + colour + " -> " + more + " -> " + colour);
    EXPECT_TRUE(near(centre(), {0, 255, 0}, 0));
    EXPECT_TRUE(watches(files, dir / "colour.glsl"));
    EXPECT_TRUE(watches(files, dir / "more.glsl"));
}

// What the viewer watches is what the last compile read, so that the edit that fixes a
// failed compile triggers the next reload.
TEST_F(HotReload, dependenciesAreWhatTheLastCompileReadOrLookedFor) {
    const fs::path vertex = glsl::builtinShaderDir() / "phong.vert";
    writeShader(dir, "0.0, 1.0, 0.0");
    render::ShaderFiles files(vertex, dir / "paint.frag");
    ASSERT_EQ(reload(files), std::nullopt);
    EXPECT_TRUE(watches(files, glsl::builtinShaderDir() / "shared.h"));  // phong.vert's include

    // An include that is not found: watched where it was looked for, so creating it counts.
    std::ofstream(dir / "paint.frag") << "#version 460\n#extension GL_GOOGLE_include_directive : require\n"
                                         "#include \"tint.glsl\"\n"
                                         "layout(location = 0) out vec4 outColor;\n"
                                         "void main() { outColor = vec4(kTint, 1.0); }\n";
    ASSERT_TRUE(reload(files).has_value());
    EXPECT_TRUE(watches(files, dir / "tint.glsl"));
    EXPECT_TRUE(watches(files, glsl::builtinShaderDir() / "tint.glsl"));
    EXPECT_FALSE(watches(files, dir / "colour.glsl"));  // no longer included
    EXPECT_TRUE(watches(files, dir / "paint.frag"));
    EXPECT_TRUE(watches(files, vertex));

    // An include that fails to compile, and one refused unread, are watched too.
    std::ofstream(dir / "tint.glsl") << "#include \"pipe.glsl\"\nconst vec3 kTint = vec3(1.0, 0.0;\n";
    ASSERT_EQ(::mkfifo((dir / "pipe.glsl").c_str(), 0600), 0);
    ASSERT_TRUE(reload(files).has_value());
    EXPECT_TRUE(watches(files, dir / "tint.glsl"));
    EXPECT_TRUE(watches(files, dir / "pipe.glsl"));
    EXPECT_FALSE(watches(files, glsl::builtinShaderDir() / "tint.glsl"));  // found: not looked for there

    std::ofstream(dir / "tint.glsl") << "const vec3 kTint = vec3(0.0, 0.0, 1.0);\n";
    ASSERT_EQ(reload(files), std::nullopt);
    EXPECT_TRUE(near(centre(), {0, 0, 255}, 0));
    EXPECT_FALSE(watches(files, dir / "pipe.glsl"));
}

}  // namespace
}  // namespace vkphong::test
