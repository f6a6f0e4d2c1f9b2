// The material maps in the Phong model (issue 20 problem 7; docs/scene_format.md,
// "Material maps"), each against its line of the equation on the CPU: a face-on square
// with UNORM textures of nearest texels, so every texel is read exactly.
#include "gpu_environment.h"
#include "material_scene.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace vkphong::test {
namespace {

constexpr uint32_t kSize = 64;
// The centres of the four quarters (one texel each of a 2x2 map): TL, TR, BL, BR texels.
constexpr std::array<glm::uvec2, 4> kQuarters{{{16, 16}, {48, 16}, {16, 48}, {48, 48}}};
const std::vector<glm::u8vec4> kTexels{{255, 128, 64, 255}, {200, 100, 50, 255}, {30, 60, 90, 255}, {188, 10, 240, 255}};

glm::vec3 unorm(glm::u8vec4 texel) { return glm::vec3(texel) / 255.0f; }

scene::TextureMap map(uint32_t texture) { return {texture, 0, glm::mat3(1.0f), 1.0f}; }

class MaterialMaps : public ValidatedTest {};

TEST_F(MaterialMaps, emissiveMapScalesKe) {
    scene::Material m = diffuseOnly(glm::vec3(0.0f));
    m.ke = {1.0f, 0.5f, 0.25f};
    m.emissiveMap = map(0);
    scene::Scene s = squareScene({square()}, {m});
    s.textures = {texture(2, 2, kTexels)};
    const Pixels p = renderScene(s);
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_TRUE(near(p.at(kQuarters[i].x, kQuarters[i].y), toUnorm8(m.ke * unorm(kTexels[i])))) << "texel " << i;
}

TEST_F(MaterialMaps, occlusionScalesTheAmbientTermByItsStrength) {
    scene::Material m = diffuseOnly(glm::vec3(0.25f));
    m.ka = glm::vec3(1.0f);
    m.occlusionMap = map(0);
    m.occlusionMap->strength = 0.5f;
    scene::Scene s = squareScene({square()}, {m}, {0, 0, 1}, 0.6f);
    s.textures = {texture(2, 2, kTexels)};
    const Pixels p = renderScene(s);
    for (std::size_t i = 0; i < 4; ++i) {
        // I = ka La (1 + strength (r - 1)) + kd Ld N.L
        const float occlusion = 1.0f + 0.5f * (float(kTexels[i].r) / 255.0f - 1.0f);
        EXPECT_TRUE(near(p.at(kQuarters[i].x, kQuarters[i].y), toUnorm8(glm::vec3(0.6f * occlusion + 0.25f))))
            << "texel " << i;
    }
}

// A constant normal map tilting N by `tangentSpace` (encoded to bytes) lights the square
// as the plane with that normal: kd max(0, N'.L), N' = normalize(T x + B y + N z) with
// T = +x (u grows with x), B = +y (glTF: the image's up), N = +z.
glm::vec3 tiltedPlaneLight(glm::u8vec4 texel, glm::vec3 L, float scale) {
    glm::vec3 t = unorm(texel) * 2.0f - 1.0f;
    t.x *= scale;
    t.y *= scale;
    return glm::vec3(std::max(0.0f, glm::dot(glm::normalize(t), glm::normalize(L))));
}

void expectTiltedPlane(bool withTangents) {
    const glm::u8vec4 texel{191, 90, 238, 255};  // about (0.5, -0.29, 0.87)
    const glm::vec3 L{1.0f, 0.4f, 1.0f};
    scene::Mesh mesh = square();
    if (withTangents)
        for (scene::Vertex& v : mesh.vertices) v.tangent = {1.0f, 0.0f, 0.0f, 1.0f};
    scene::Material m = diffuseOnly(glm::vec3(1.0f));
    m.normalMap = map(0);
    m.normalMap->strength = 0.8f;
    scene::Scene s = squareScene({mesh}, {m}, L);
    s.textures = {texture(1, 1, {texel})};
    for (const auto interpolation : {render::Interpolation::Phong, render::Interpolation::Flat}) {
        const Pixels p = renderScene(s, {.interpolation = interpolation});
        for (const glm::uvec2 at : kQuarters)
            EXPECT_TRUE(near(p.at(at.x, at.y), toUnorm8(tiltedPlaneLight(texel, L, 0.8f))))
                << (withTangents ? "the mesh's tangents" : "tangents from the uvs") << ", interpolation " << uint32_t(interpolation)
                << " at " << at.x << "," << at.y;
    }
}

TEST_F(MaterialMaps, aTiltedNormalMapLightsAsTheTiltedPlaneWithVertexTangents) { expectTiltedPlane(true); }

TEST_F(MaterialMaps, aTiltedNormalMapLightsAsTheTiltedPlaneWithTangentsFromTheUvs) { expectTiltedPlane(false); }

TEST_F(MaterialMaps, metallicRoughnessSetsKdPerTexel) {
    // kd = base (1 - m / 2), m = metallic * B; ka follows kd.
    scene::Material m = diffuseOnly(glm::vec3(0.0f));
    m.kaFollowsKd = true;
    m.metallicRoughness = scene::MetallicRoughness{map(0), {1.0f, 0.5f, 0.25f}, 0.8f, 1.0f};
    scene::Scene s = squareScene({square()}, {m}, {0, 0, 1}, 0.2f);
    s.textures = {texture(2, 2, kTexels)};
    const Pixels p = renderScene(s);
    for (std::size_t i = 0; i < 4; ++i) {
        const float metallic = 0.8f * float(kTexels[i].b) / 255.0f;
        const glm::vec3 kd = m.metallicRoughness->base * (1.0f - 0.5f * metallic);
        EXPECT_TRUE(near(p.at(kQuarters[i].x, kQuarters[i].y), toUnorm8(kd * 1.2f))) << "texel " << i;
    }
}

TEST_F(MaterialMaps, metallicRoughnessSetsKsAndShininessPerTexel) {
    // Blinn with the light along the view: N.H = 1, so the specular term is ks whatever n is;
    // and with a tilted light, (N.H)^n with n = 2 / r^4 - 2 from the texel's roughness.
    scene::Material m = diffuseOnly(glm::vec3(0.0f));
    m.metallicRoughness = scene::MetallicRoughness{map(0), {1.0f, 0.5f, 0.25f}, 1.0f, 1.0f};
    const std::vector<glm::u8vec4> texels{{0, 180, 255, 255}, {0, 180, 0, 255}, {0, 120, 128, 255}, {0, 255, 64, 255}};
    const glm::vec3 L = glm::normalize(glm::vec3(0.3f, 0.0f, 1.0f));
    scene::Scene s = squareScene({square()}, {m}, L);
    s.textures = {texture(2, 2, texels)};
    s.camera.projection = scene::Camera::Projection::Orthographic;  // V = +z everywhere
    const Pixels p = renderScene(s, {.mode = render::ShadingMode::Blinn, .term = render::Term::Specular});
    for (std::size_t i = 0; i < 4; ++i) {
        const float metallic = float(texels[i].b) / 255.0f, roughness = float(texels[i].g) / 255.0f;
        const glm::vec3 ks = glm::mix(glm::vec3(0.04f), m.metallicRoughness->base, metallic);
        const float alpha = roughness * roughness, n = std::clamp(2.0f / (alpha * alpha) - 2.0f, 0.0f, 1000.0f);
        const float NH = glm::normalize(L + glm::vec3(0, 0, 1)).z;
        EXPECT_TRUE(near(p.at(kQuarters[i].x, kQuarters[i].y), toUnorm8(ks * std::pow(NH, n)))) << "texel " << i;
    }
}

// The texel KHR_texture_transform's uv' = T (uv, 1) picks at pixel (x, y), REPEAT wrapping.
std::size_t texelAt(const glm::mat3& T, glm::vec2 uv) {
    const glm::vec2 t = glm::vec2(T * glm::vec3(uv, 1.0f));
    const glm::vec2 f = t - glm::floor(t);
    return std::size_t(f.y >= 0.5f) * 2 + std::size_t(f.x >= 0.5f);
}

// Whether uv' is well inside a texel (a quarter of [0, 1)^2), away from where rounding decides.
bool insideATexel(const glm::mat3& T, glm::vec2 uv) {
    const glm::vec2 t = glm::vec2(T * glm::vec3(uv, 1.0f)) * 2.0f;
    const glm::vec2 f = t - glm::floor(t);
    return f.x > 0.1f && f.x < 0.9f && f.y > 0.1f && f.y < 0.9f;
}

TEST_F(MaterialMaps, textureTransformMovesTexelsWhereTheFormulaSays) {
    // glTF's order: translation * rotation * scale.
    glm::mat3 T(1.0f);
    T[2] = glm::vec3(0.3f, 0.1f, 1.0f);  // offset
    const float r = 0.6f;
    const glm::mat3 rotation(std::cos(r), -std::sin(r), 0.0f, std::sin(r), std::cos(r), 0.0f, 0.0f, 0.0f, 1.0f);
    const glm::mat3 scale(1.5f, 0.0f, 0.0f, 0.0f, 0.7f, 0.0f, 0.0f, 0.0f, 1.0f);
    T = T * rotation * scale;
    scene::Material m = diffuseOnly(glm::vec3(1.0f));
    m.texture = {0, 0, T, 1.0f};
    scene::Scene s = squareScene({square()}, {m});
    s.textures = {texture(2, 2, kTexels)};
    const Pixels p = renderScene(s);
    int checked = 0;
    for (uint32_t y = 2; y < kSize; y += 5)
        for (uint32_t x = 2; x < kSize; x += 5) {
            const glm::vec2 w = worldAt(x, y, kSize), uv{(w.x + 1.0f) / 2.0f, (1.0f - w.y) / 2.0f};
            if (!insideATexel(T, uv)) continue;
            ++checked;
            EXPECT_TRUE(near(p.at(x, y), toUnorm8(unorm(kTexels[texelAt(T, uv)])))) << x << "," << y;
        }
    EXPECT_GT(checked, 60);
}

TEST_F(MaterialMaps, pixelsAlongATrianglesEdgeSampleTheRightMipLevel) {
    // Magnified 32 times: level 0 everywhere. A wrong level of detail in the 2x2 quads
    // the diagonal cuts (the helper lanes' uv) would show the 1x1 level's mean there.
    scene::Material m = diffuseOnly(glm::vec3(1.0f));
    m.texture = map(0);
    scene::Scene s = squareScene({square()}, {m});
    s.textures = {texture(2, 2, kTexels)};
    s.textures[0].sampler.mipmaps = true;
    s.textures[0].sampler.min = scene::Filter::Linear;
    const Pixels p = renderScene(s);
    for (uint32_t i = 2; i < kSize - 2; ++i) {
        if (i >= 30 && i < 34) continue;  // where the quarters meet
        const std::size_t texel = (i < 32) ? 0 : 3;  // the diagonal runs through TL and BR
        for (const uint32_t x : {i - 1, i, i + 1})
            EXPECT_TRUE(near(p.at(x, i), toUnorm8(unorm(kTexels[texel])))) << x << "," << i;
    }
}

TEST_F(MaterialMaps, texCoordOneSamplesByTheSecondUvSet) {
    scene::Mesh mesh = square();
    for (scene::Vertex& v : mesh.vertices) v.uv1 = {1.0f - v.uv.x, 1.0f - v.uv.y};  // turned half a turn
    scene::Material m = diffuseOnly(glm::vec3(1.0f));
    m.texture = map(0);
    m.texture->texCoord = 1;
    scene::Scene s = squareScene({mesh}, {m});
    s.textures = {texture(2, 2, kTexels)};
    const Pixels p = renderScene(s);
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_TRUE(near(p.at(kQuarters[i].x, kQuarters[i].y), toUnorm8(unorm(kTexels[3 - i])))) << "quarter " << i;
}

}  // namespace
}  // namespace vkphong::test
