// Alpha (issue 20 problem 7; docs/scene_format.md, "Alpha"): material alpha = alpha *
// base texel a * vertex a; MASK discards below the cutoff, BLEND draws after the opaque
// draws, back to front, over what is behind; OPAQUE ignores it; the image's alpha stays 1.
#include "gpu_environment.h"
#include "material_scene.h"

#include "draw_order.h"

#include <glm/gtc/matrix_transform.hpp>

namespace vkphong::test {
namespace {

constexpr uint32_t kSize = 64;

// A 4x1 base colour texture of white texels with alphas 0, 85, 170, 255: one per column
// quarter of the square.
scene::Texture alphaRamp() {
    return texture(4, 1, {{255, 255, 255, 0}, {255, 255, 255, 85}, {255, 255, 255, 170}, {255, 255, 255, 255}});
}

uint8_t alphaAt(const Pixels& p, uint32_t x, uint32_t y) { return p.rgba.at((std::size_t(y) * p.width + x) * 4 + 3); }

class Alpha : public ValidatedTest {};

TEST_F(Alpha, maskDiscardsTheTexelsBelowTheCutoff) {
    scene::Material m = diffuseOnly(glm::vec3(1.0f));
    m.texture = scene::TextureMap{0, 0, glm::mat3(1.0f), 1.0f};
    m.alphaMode = scene::AlphaMode::Mask;
    m.alphaCutoff = 0.5f;
    scene::Scene s = squareScene({square()}, {m});
    s.background = {0.0f, 0.0f, 1.0f};
    s.textures = {alphaRamp()};
    // alphas 0, 1/3, 2/3, 1 (times the material's 1, then 0.6): drawn where >= 0.5.
    for (const float alpha : {1.0f, 0.6f}) {
        s.materials[0].alpha = alpha;
        const Pixels p = renderScene(s);
        for (uint32_t quarter = 0; quarter < 4; ++quarter) {
            const bool drawn = alpha * float(quarter) / 3.0f >= 0.5f;
            for (const uint32_t x : {quarter * 16 + 1, quarter * 16 + 14}) {
                const glm::ivec3 expected = drawn ? glm::ivec3(255) : glm::ivec3(0, 0, 255);
                EXPECT_TRUE(near(p.at(x, 32), expected)) << "alpha " << alpha << ", column " << x;
            }
        }
    }
}

TEST_F(Alpha, opaqueIgnoresAlpha) {
    scene::Material m = diffuseOnly(glm::vec3(1.0f));
    m.texture = scene::TextureMap{0, 0, glm::mat3(1.0f), 1.0f};
    m.alpha = 0.2f;
    scene::Scene s = squareScene({square()}, {m});
    s.textures = {alphaRamp()};
    const Pixels p = renderScene(s);
    for (const uint32_t x : {2u, 20u, 40u, 60u}) EXPECT_TRUE(near(p.at(x, 32), glm::ivec3(255))) << x;
}

// Blended red (far) and green (near) squares over an opaque white one behind both,
// listed in `order`: whatever the list's order, white first, then red, then green.
scene::Scene blendScene(const std::array<int, 3>& order) {
    const std::array<float, 3> depth{-0.4f, -0.2f, -0.8f};  // red, green, white
    const std::array<glm::vec3, 3> color{{{1, 0, 0}, {0, 1, 0}, {1, 1, 1}}};
    std::vector<scene::Mesh> meshes;
    std::vector<scene::Material> materials;
    for (const int i : order) {
        meshes.push_back(square(depth[i]));
        scene::Material m = diffuseOnly(color[i]);
        if (i < 2) {
            m.alphaMode = scene::AlphaMode::Blend;
            m.alpha = 0.5f;
        }
        materials.push_back(m);
    }
    return squareScene(meshes, materials);
}

TEST_F(Alpha, blendGivesTheSameImageInEitherDrawOrder) {
    const Pixels a = renderScene(blendScene({0, 1, 2}));
    const Pixels b = renderScene(blendScene({2, 1, 0}));
    const Pixels c = renderScene(blendScene({1, 2, 0}));
    EXPECT_TRUE(a.rgba == b.rgba);
    EXPECT_TRUE(a.rgba == c.rgba);
    // green over (red over white): 0.5 G + 0.5 (0.5 R + 0.5 W).
    EXPECT_TRUE(near(a.center(), toUnorm8(glm::vec3(0.5f, 0.75f, 0.25f)), 2));
    EXPECT_EQ(alphaAt(a, 32, 32), 255) << "the image's alpha stays 1";
}

TEST_F(Alpha, blendMultipliesMaterialTexelAndVertexAlpha) {
    scene::Mesh mesh = square(0.0f, {glm::vec4(1, 1, 1, 0.5f), glm::vec4(1, 1, 1, 0.5f), glm::vec4(1, 1, 1, 0.5f),
                                     glm::vec4(1, 1, 1, 0.5f)});
    scene::Material m = diffuseOnly(glm::vec3(1.0f));
    m.texture = scene::TextureMap{0, 0, glm::mat3(1.0f), 1.0f};
    m.alphaMode = scene::AlphaMode::Blend;
    m.alpha = 0.8f;
    scene::Scene s = squareScene({mesh}, {m});
    s.textures = {alphaRamp()};
    const Pixels p = renderScene(s);  // over black: I = alpha
    for (uint32_t quarter = 0; quarter < 4; ++quarter) {
        const float alpha = 0.8f * float(quarter) / 3.0f * 0.5f;
        EXPECT_TRUE(near(p.at(quarter * 16 + 8, 32), toUnorm8(glm::vec3(alpha)))) << "quarter " << quarter;
    }
}

TEST(DrawOrder, blendedDrawsComeLastBackToFrontByTheirCentreInViewSpace) {
    // Without a device: the order is computed from the meshes' bounds and the draws' matrices.
    scene::Draw front{.mesh = 0, .material = 1}, back{.mesh = 0, .material = 1}, opaque{.mesh = 0, .material = 0};
    front.model = glm::translate(glm::mat4(1.0f), {0, 0, 2});
    back.model = glm::translate(glm::mat4(1.0f), {0, 0, -3});
    const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
    const std::vector<glm::vec3> centres{glm::vec3(0.0f)};
    const std::vector<bool> blendedMaterials{false, true};
    const auto order = render::drawOrder(
        {front, opaque, back}, [&](const scene::Draw& d) { return bool(blendedMaterials[d.material]); },
        [&](const scene::Draw& d) { return centres[d.mesh]; }, view);
    EXPECT_EQ(order, (std::vector<std::size_t>{1, 2, 0}));
}

}  // namespace
}  // namespace vkphong::test
