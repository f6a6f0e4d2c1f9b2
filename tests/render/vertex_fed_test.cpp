// Vertex-fed draws (render/vertex_fed.h): a renderer whose scene has plain materials
// pushes to the vertex stage alone and draws with the vertex-fed pairs; its image is the
// other renderer's byte for byte, and it is vertex-fed only where nothing else reads
// the push constants or the material buffers in the fragment stage.
#include "gpu_environment.h"
#include "material_scene.h"

#include "render/vertex_fed.h"
#include "scenefile/loader.h"
#include "scenefile/model_scene.h"

#include <stdexcept>

namespace vkphong::test {
namespace {

namespace fs = std::filesystem;

void expectFedEqualsPushToBoth(const scene::Scene& scene, RenderRequest request, const std::string& what) {
    ASSERT_TRUE(render::plainMaterials(scene)) << what;
    request.plainMaterials = false;
    const Pixels both = renderScene(scene, request);
    request.plainMaterials = true;
    const Pixels fed = renderScene(scene, request);
    EXPECT_TRUE(both.rgba == fed.rgba) << what;
}

void expectFedEqualsPushToBothInEveryMode(const scene::Scene& scene, const std::string& name) {
    forEveryMode([&](const RenderRequest& request, const std::string& what) {
        expectFedEqualsPushToBoth(scene, request, name + ", " + what);
    });
}

class VertexFed : public ValidatedTest {};

TEST_F(VertexFed, everyShippedSceneMatchesThePushToBothStages) {
    // Closed meshes, two-sided planes, mirrored blocks, lines and points, every light kind.
    for (const char* file : {"robot_arm.json", "robot_arm_lamp.json", "human_figure.json", "phong_gallery.json",
                             "point_falloff.json", "connecting_primitives.json"})
        expectFedEqualsPushToBothInEveryMode(scenefile::loadScene(fs::path(VKPHONG_SCENES) / file), file);
}

TEST_F(VertexFed, vertexColoursPointsAndLinesMatchThePushToBothStages) {
    for (const char* file : {"vertex_colors.gltf", "points_and_lines.gltf"})
        expectFedEqualsPushToBothInEveryMode(scenefile::sceneForModel(fs::path(VKPHONG_TEST_DATA_DIR) / "gltf" / file),
                                             file);
}

TEST_F(VertexFed, aTwoSidedSquareSeenFromBehindIsLitOnTheSideFacingTheEye) {
    // Its normals face away from the eye and the light: only twoSided, which the vertex
    // shader hands the fragment shader, turns N to the eye and lets the light in.
    scene::Mesh back = square(0.0f);
    for (scene::Vertex& v : back.vertices) v.normal = {0, 0, -1};
    back.twoSided = true;
    const scene::Scene s = squareScene({back}, {diffuseOnly(glm::vec3(0.6f))}, {0.0f, 0.0f, 1.0f}, 0.2f);
    for (const auto interpolation : {render::Interpolation::Phong, render::Interpolation::Gouraud}) {
        RenderRequest request;
        request.interpolation = interpolation;
        expectFedEqualsPushToBoth(s, request, "interpolation " + std::to_string(std::uint32_t(interpolation)));
        request.plainMaterials = true;
        EXPECT_TRUE(near(renderScene(s, request).center(), toUnorm8(phongDiffuse(s.materials[0], s, {0, 0, 1}))));
    }
}

TEST_F(VertexFed, multisampledAndSplitFramesMatchThePushToBothStages) {
    const scene::Scene gallery = scenefile::loadScene(fs::path(VKPHONG_SCENES) / "phong_gallery.json");
    RenderRequest request;
    request.samples = 4;
    expectFedEqualsPushToBoth(gallery, request, "4 samples");
    request.samples = 1;
    request.trianglesPerPart = 50;  // many submissions, each binding again
    expectFedEqualsPushToBoth(gallery, request, "frame parts");
}

render::RendererConfig plainConfig() {
    render::RendererConfig config;
    config.extent = {32, 32};
    config.plainMaterials = true;
    return config;
}

TEST_F(VertexFed, onlyTheBuiltInLeanPairsWithoutInstrumentsAreVertexFed) {
    EXPECT_TRUE(render::Renderer(device(), plainConfig()).vertexFed());
    render::RendererConfig config = plainConfig();
    config.plainMaterials = false;
    EXPECT_FALSE(render::Renderer(device(), config).vertexFed());
    config = plainConfig();
    config.instruments = true;  // the ID pass's fragment shader reads drawIndex
    EXPECT_FALSE(render::Renderer(device(), config).vertexFed());
    config = plainConfig();
    config.leanBuiltins = false;  // the full pair reads the push constants in both stages
    EXPECT_FALSE(render::Renderer(device(), config).vertexFed());
}

TEST_F(VertexFed, aSceneWithMapsOrAlphaIsRefused) {
    render::Renderer renderer(device(), plainConfig());
    scene::Material mapped = diffuseOnly(glm::vec3(0.5f));
    mapped.texture = scene::TextureMap{0, 0, glm::mat3(1.0f), 1.0f};
    scene::Scene s = squareScene({square(0.0f)}, {mapped}, {0.0f, 0.0f, 1.0f}, 0.2f);
    s.textures = {texture(1, 1, {{255, 255, 255, 255}})};
    EXPECT_THROW(renderer.setScene(s), std::logic_error);
    s.materials[0] = diffuseOnly(glm::vec3(0.5f));
    s.materials[0].alphaMode = scene::AlphaMode::Blend;
    EXPECT_THROW(renderer.setScene(s), std::logic_error);
    s.materials[0].alphaMode = scene::AlphaMode::Opaque;
    EXPECT_NO_THROW(renderer.setScene(s));
}

TEST(PlainMaterials, opaqueWithoutMapsOnly) {
    scene::Scene s;
    EXPECT_TRUE(render::plainMaterials(s));  // no materials: the default one is plain
    s.materials = {diffuseOnly(glm::vec3(0.5f)), diffuseOnly(glm::vec3(0.2f))};
    EXPECT_TRUE(render::plainMaterials(s));
    for (const auto mode : {scene::AlphaMode::Mask, scene::AlphaMode::Blend}) {
        s.materials[1].alphaMode = mode;
        EXPECT_FALSE(render::plainMaterials(s));
    }
    s.materials[1].alphaMode = scene::AlphaMode::Opaque;
    s.materials[1].emissiveMap = scene::TextureMap{0, 0, glm::mat3(1.0f), 1.0f};
    EXPECT_FALSE(render::plainMaterials(s));
}

}  // namespace
}  // namespace vkphong::test
