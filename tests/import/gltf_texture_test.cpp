// Textures, texture coordinates and vertex colours as glTF import reads them, from the
// hand-made files of tests/data/gltf (make_features.py says what each holds).
#include "scenefile/loader.h"
#include "scenefile/model_scene.h"

#include "gltf_data.h"
#include "test_util.h"

#include <gtest/gtest.h>

namespace vkphong::import {
namespace {

TEST(GltfTextures, aBaseColorTextureIsDecodedWithItsSamplerAndUsedByItsMaterial) {
    const scene::Scene s = scenefile::sceneForModel(test::gltfData("textured_quad.gltf"));
    ASSERT_EQ(s.textures.size(), 1u);
    const scene::Texture& t = s.textures[0];
    EXPECT_EQ(t.width, 2u);
    EXPECT_EQ(t.height, 2u);
    EXPECT_TRUE(t.srgb);
    // make_features.py's QUAD_TEXELS, top row first, alpha 255 added.
    EXPECT_EQ(t.rgba, (std::vector<std::uint8_t>{255, 128, 64, 255, 200, 100, 50, 255, 30, 60, 90, 255, 188, 188, 188, 255}));
    EXPECT_EQ(t.sampler, (scene::Sampler{scene::Wrap::ClampToEdge, scene::Wrap::ClampToEdge, scene::Filter::Nearest, scene::Filter::Nearest, false,
                                  scene::Filter::Nearest}));
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].texture, scene::TextureMap{0});
    EXPECT_TRUE(s.materials[0].kaFollowsKd);
    test::expectNear(s.materials[0].kd, glm::vec3(0.8f, 0.9f, 1.0f), 1e-6);
}

TEST(GltfTextures, texCoordsAreReadPerVertexAndTheDefaultSamplerIsTrilinearRepeat) {
    const scene::Scene s = scenefile::sceneForModel(test::gltfData("mipmapped_checker.gltf"));
    ASSERT_EQ(s.textures.size(), 1u);
    EXPECT_EQ(s.textures[0].width, 64u);
    EXPECT_EQ(s.textures[0].sampler, (scene::Sampler{scene::Wrap::Repeat, scene::Wrap::Repeat, scene::Filter::Linear, scene::Filter::Linear, true,
                                              scene::Filter::Linear}));
    const scene::Mesh& mesh = s.meshes.at(0);
    ASSERT_EQ(mesh.vertices.size(), 4u);
    const float h = 0.5f / 64.0f;  // the half-texel shift of the file
    for (const scene::Vertex& v : mesh.vertices) {
        // TL (-1, 1) -> (h, h), BR (1, -1) -> (4 + h, 4 + h): u = 2 (x + 1) + h, v = 2 (1 - y) + h.
        EXPECT_NEAR(v.uv.x, 2.0f * (v.position.x + 1.0f) + h, 1e-6f);
        EXPECT_NEAR(v.uv.y, 2.0f * (1.0f - v.position.y) + h, 1e-6f);
        test::expectNear(glm::vec3(v.color), glm::vec3(1.0f), 0.0);  // no COLOR_0: white
    }
}

TEST(GltfTextures, normalizedByteColoursAreReadAsLinearRgbWithoutAlpha) {
    const scene::Scene s = scenefile::sceneForModel(test::gltfData("vertex_colors.gltf"));
    const scene::Mesh& mesh = s.meshes.at(0);
    ASSERT_EQ(mesh.vertices.size(), 6u);
    for (std::size_t i = 0; i < 3; ++i) test::expectNear(glm::vec3(mesh.vertices[i].color), glm::vec3(255, 128, 64) / 255.0f, 1e-6);
    for (std::size_t i = 3; i < 6; ++i) test::expectNear(glm::vec3(mesh.vertices[i].color), glm::vec3(51, 102, 153) / 255.0f, 1e-6);
    EXPECT_TRUE(s.textures.empty());
    EXPECT_FALSE(s.materials.at(0).texture);
    EXPECT_TRUE(s.materials.at(0).kaFollowsKd);  // the default material: ka follows kd too
}

TEST(GltfTextures, aSceneOverrideKeepsTheTextureAndGivingKaStopsItFollowingKd) {
    test::TempDir dir;
    const std::string model = test::gltfData("textured_quad.gltf").string();
    const auto scene = dir.write("s.json", R"({"format": "vkphong-scene/1", "camera": {"fit": true}, "root": {"children": [
        {"import": ")" + model + R"(", "materials": {"Textured": {"kd": [0.5, 0.5, 0.5]}}},
        {"import": ")" + model + R"(", "materials": {"Textured": {"ka": [0.1, 0.1, 0.1]}}}]}})");
    const scene::Scene s = scenefile::loadScene(scene);
    ASSERT_EQ(s.textures.size(), 1u);  // one file imported twice: its texture once
    ASSERT_EQ(s.materials.size(), 2u);
    EXPECT_EQ(s.materials[0].texture, scene::TextureMap{0});
    EXPECT_TRUE(s.materials[0].kaFollowsKd);
    test::expectNear(s.materials[0].ka, glm::vec3(0.5f), 0.0);
    EXPECT_EQ(s.materials[1].texture, scene::TextureMap{0});
    EXPECT_FALSE(s.materials[1].kaFollowsKd);
}

}  // namespace
}  // namespace vkphong::import
