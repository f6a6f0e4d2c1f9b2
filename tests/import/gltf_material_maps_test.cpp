// glTF's material maps, alpha and the vertex attributes they use, as the importer fills
// the scene (issue 20, problem 7), from make_features.py's material_maps.gltf; and the
// textureInfo math (KHR_texture_transform) in closed form.
#include "gltf/gltf_material_maps.h"
#include "scenefile/model_scene.h"

#include "gltf_data.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <map>
#include <numbers>

namespace vkphong::import {
namespace {

using test::gltfData;

class GltfMaterialMaps : public ::testing::Test {
protected:
    static void SetUpTestSuite() { scene_ = scenefile::sceneForModel(gltfData("material_maps.gltf")); }
    static const scene::Material& material(std::size_t i) { return scene_.materials.at(i); }
    static scene::Scene scene_;
};
scene::Scene GltfMaterialMaps::scene_;

TEST_F(GltfMaterialMaps, anImageUsedAsColourAndAsDataBecomesTwoTexturesOnlyTheColourOneSrgb) {
    // In the order the maps are read: base colour (texture 0), emissive (texture 1: the
    // same image, another sampler), occlusion (texture 0 as data), normal and
    // metallic-roughness (texture 2, one data texture for both).
    ASSERT_EQ(scene_.textures.size(), 4u);
    EXPECT_TRUE(scene_.textures[0].srgb);
    EXPECT_TRUE(scene_.textures[1].srgb);
    EXPECT_FALSE(scene_.textures[2].srgb);
    EXPECT_FALSE(scene_.textures[3].srgb);
    EXPECT_EQ(scene_.textures[0].rgba, scene_.textures[2].rgba);
    EXPECT_EQ(scene_.textures[0].sampler, scene_.textures[2].sampler);  // textures[0]'s nearest sampler
    EXPECT_EQ(scene_.textures[3].rgba, (std::vector<std::uint8_t>{128, 128, 255, 255, 128, 128, 255, 255, 128, 128, 255, 255,
                                                                   128, 128, 255, 255}));
}

TEST_F(GltfMaterialMaps, eachMapKeepsItsTextureTexCoordAndStrength) {
    const scene::Material& m = material(0);
    EXPECT_EQ(m.texture, scene::TextureMap{0});
    ASSERT_TRUE(m.occlusionMap && m.normalMap && m.emissiveMap && m.metallicRoughness);
    EXPECT_EQ(m.occlusionMap->texture, 2u);
    EXPECT_FLOAT_EQ(m.occlusionMap->strength, 0.25f);
    EXPECT_EQ(m.normalMap->texture, 3u);
    EXPECT_FLOAT_EQ(m.normalMap->strength, 0.5f);
    EXPECT_EQ(m.emissiveMap->texture, 1u);
    EXPECT_EQ(m.emissiveMap->texCoord, 1u);  // KHR_texture_transform's texCoord overrides the textureInfo's 0
    EXPECT_EQ(m.metallicRoughness->map.texture, 3u);
    EXPECT_EQ(m.metallicRoughness->map.texCoord, 1u);
    test::expectNear(m.metallicRoughness->base, glm::vec3(0.5f, 0.6f, 0.7f), 1e-6);
    EXPECT_FLOAT_EQ(m.metallicRoughness->metallic, 0.3f);
    EXPECT_FLOAT_EQ(m.metallicRoughness->roughness, 0.6f);
}

TEST_F(GltfMaterialMaps, theEmissiveMapsKeIsItsFactorTimesTheStrengthUnclamped) {
    test::expectNear(material(0).ke, glm::vec3(2.0f, 1.0f, 0.5f), 1e-6);
}

TEST_F(GltfMaterialMaps, alphaAndAlphaModeAreTheFilesAndTheDefaultsOtherwise) {
    EXPECT_FLOAT_EQ(material(0).alpha, 0.4f);
    EXPECT_EQ(material(0).alphaMode, scene::AlphaMode::Mask);
    EXPECT_FLOAT_EQ(material(0).alphaCutoff, 0.3f);
    EXPECT_FLOAT_EQ(material(1).alpha, 0.5f);
    EXPECT_EQ(material(1).alphaMode, scene::AlphaMode::Blend);
    EXPECT_FLOAT_EQ(material(1).alphaCutoff, 0.5f);
    EXPECT_FALSE(material(1).texture || material(1).emissiveMap || material(1).metallicRoughness);
}

// KHR_texture_transform: uv' = T R S uv with offset (0.5, 0.25), rotation pi/2, scale
// (2, 3): S gives (2u, 3v), R (a quarter turn, u' = u cos + v sin, v' = -u sin + v cos)
// gives (3v, -2u), T adds the offset.
TEST_F(GltfMaterialMaps, theTextureTransformIsTranslationTimesRotationTimesScale) {
    const glm::mat3& m = material(0).emissiveMap->uvTransform;
    for (const glm::vec2 uv : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(0, 1), glm::vec2(0.3f, 0.7f)}) {
        const glm::vec3 got = m * glm::vec3(uv, 1.0f);
        test::expectNear(glm::vec2(got), glm::vec2(3.0f * uv.y + 0.5f, -2.0f * uv.x + 0.25f), 1e-6);
        EXPECT_NEAR(got.z, 1.0f, 1e-6f);
    }
    EXPECT_EQ(material(0).texture->uvTransform, glm::mat3(1.0f));  // no extension: the identity
}

// The extension's example: the lower left quadrant of the image, turned a quarter:
// offset (0, 1), rotation pi/2, scale 0.5 take the unit square's corners to [0, 0.5] x [0.5, 1].
TEST(GltfTextureTransform, theSpecificationsExampleSamplesTheLowerLeftQuadrant) {
    const glm::mat3 m = uvTransform({0.0f, 1.0f}, std::numbers::pi_v<float> / 2.0f, {0.5f, 0.5f});
    const auto at = [&](float u, float v) { return glm::vec2(m * glm::vec3(u, v, 1.0f)); };
    test::expectNear(at(0, 0), glm::vec2(0.0f, 1.0f), 1e-6);
    test::expectNear(at(1, 0), glm::vec2(0.0f, 0.5f), 1e-6);
    test::expectNear(at(1, 1), glm::vec2(0.5f, 0.5f), 1e-6);
    test::expectNear(at(0, 1), glm::vec2(0.5f, 1.0f), 1e-6);
}

TEST_F(GltfMaterialMaps, colourWithAlphaTangentAndTheSecondUvSetArePerVertex) {
    // By corner: COLOR_0 (float VEC4), TEXCOORD_0 and TEXCOORD_1 = TEXCOORD_0 / 2.
    struct Corner {
        glm::vec4 color;
        glm::vec2 uv;
    };
    const std::map<std::pair<float, float>, Corner> expected = {
        {{-1.0f, 1.0f}, {{1, 0, 0, 0.25f}, {0, 0}}},
        {{1.0f, 1.0f}, {{0, 1, 0, 0.5f}, {1, 0}}},
        {{1.0f, -1.0f}, {{0, 0, 1, 0.75f}, {1, 1}}},
        {{-1.0f, -1.0f}, {{1, 1, 1, 1}, {0, 1}}},
    };
    const scene::Mesh& mesh = scene_.meshes.at(0);
    ASSERT_EQ(mesh.vertices.size(), 4u);
    for (const scene::Vertex& v : mesh.vertices) {
        const Corner& c = expected.at({v.position.x, v.position.y});
        test::expectNear(v.color, c.color, 1e-6);
        test::expectNear(v.uv, c.uv, 1e-6);
        test::expectNear(v.uv1, c.uv * 0.5f, 1e-6);
        test::expectNear(v.tangent, glm::vec4(1, 0, 0, -1), 0.0);
    }
}

TEST_F(GltfMaterialMaps, anExtensionUsedButNotReadIsOneWarningNamingIt) {
    EXPECT_EQ(scene_.loadWarnings, std::vector<std::string>{gltfData("material_maps.gltf").string() +
                                                            ": extension KHR_materials_clearcoat is not supported: ignored "
                                                            "(drawn as without it)"});
}

}  // namespace
}  // namespace vkphong::import
