// The lean built-in pairs (render/builtin_variants.h) draw the full pair's image byte for
// byte, in every interpolation and shading mode, textured or not, and are used only when
// both stages are the built-in ones.
#include "gpu_environment.h"
#include "material_scene.h"

#include "builtin_variants.h"
#include "scenefile/loader.h"
#include "scenefile/model_scene.h"

namespace vkphong::test {
namespace {

namespace fs = std::filesystem;

// The full pair's pixels and the lean pair's for `scene`, `request` otherwise as given.
void expectLeanEqualsFull(const scene::Scene& scene, RenderRequest request, const std::string& what) {
    request.leanBuiltins = false;
    const Pixels full = renderScene(scene, request);
    request.leanBuiltins = true;
    const Pixels lean = renderScene(scene, request);
    EXPECT_TRUE(full.rgba == lean.rgba) << what;
}

// Every interpolation and shading mode of `scene`.
void expectLeanEqualsFullInEveryMode(const scene::Scene& scene, const std::string& name) {
    forEveryMode([&](const RenderRequest& request, const std::string& what) {
        expectLeanEqualsFull(scene, request, name + ", " + what);
    });
}

class LeanShaders : public ValidatedTest {};

TEST_F(LeanShaders, robotArmMatchesTheFullPair) {
    // Closed meshes and a two-sided plane, spot and point lights.
    expectLeanEqualsFullInEveryMode(scenefile::loadScene(fs::path(VKPHONG_SCENES) / "robot_arm.json"), "robot_arm");
}

TEST_F(LeanShaders, texturedAndVertexColouredModelsMatchTheFullPair) {
    for (const char* file : {"textured_quad.gltf", "mipmapped_checker.gltf", "vertex_colors.gltf"}) {
        expectLeanEqualsFullInEveryMode(scenefile::sceneForModel(fs::path(VKPHONG_TEST_DATA_DIR) / "gltf" / file), file);
    }
}

TEST_F(LeanShaders, materialMapsVertexColoursAndAlphaMatchTheFullPair) {
    // Every map on a vertex-coloured square, a masked and a blended one over it.
    const std::vector<glm::u8vec4> texels{{255, 128, 64, 200}, {200, 100, 50, 90}, {30, 60, 90, 255}, {188, 10, 240, 40}};
    scene::Material all = diffuseOnly(glm::vec3(0.7f));
    all.ka = glm::vec3(0.3f);
    all.ke = glm::vec3(0.2f);
    all.ks = glm::vec3(0.5f);
    all.shininess = 8.0f;
    const scene::TextureMap map{0, 0, glm::mat3(1.0f), 0.7f};
    all.texture = all.emissiveMap = all.occlusionMap = all.normalMap = map;
    all.metallicRoughness = scene::MetallicRoughness{map, {0.9f, 0.6f, 0.3f}, 0.5f, 0.7f};
    scene::Material masked = all, blended = all;
    masked.alphaMode = scene::AlphaMode::Mask;
    blended.alphaMode = scene::AlphaMode::Blend;
    blended.texture.reset();
    const std::array<glm::vec4, 4> colors{{{1, 0, 0, 1}, {0, 1, 0, 0.5f}, {0, 0, 1, 1}, {1, 1, 1, 0.2f}}};
    scene::Scene s = squareScene({square(-0.5f, colors), square(-0.3f), square(0.0f, colors)}, {all, masked, blended},
                                 {0.3f, 0.5f, 1.0f}, 0.2f);
    s.textures = {texture(2, 2, texels)};
    expectLeanEqualsFullInEveryMode(s, "material maps");
}

TEST_F(LeanShaders, multisampledImageMatchesTheFullPair) {
    RenderRequest request;
    request.samples = 4;
    expectLeanEqualsFull(scenefile::loadScene(fs::path(VKPHONG_SCENES) / "phong_gallery.json"), request, "4 samples");
}

TEST(LeanShaderChoice, onlyTheBuiltInPairIsReplaced) {
    const render::ShaderCode builtin = render::builtinShaders();
    EXPECT_TRUE(render::isBuiltinPair(builtin.vertex, builtin.fragment));
    // A custom stage keeps the full interface, and so does the built-in stage next to it.
    const render::ShaderWords lean = render::leanBuiltinPair(false, false, false);
    EXPECT_FALSE(render::isBuiltinPair(builtin.vertex, lean.fragment));
    EXPECT_FALSE(render::isBuiltinPair(lean.vertex, builtin.fragment));
}

}  // namespace
}  // namespace vkphong::test
