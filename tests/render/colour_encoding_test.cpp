// The colour encoding (docs/scene_format.md, "Colour encoding"; issue 20 problem 1):
// either way an unlit, face-on texel at full intensity comes out as its stored bytes.
// Linear samples it as stored and writes I; srgb decodes it, lights in linear values and
// the SRGB target encodes the result again.
#include "gpu_environment.h"

#include "scenefile/model_scene.h"

#include <array>

namespace vkphong::test {
namespace {

using scene::ColorEncoding;

// A square filling the frame at z = 0 (seen from z = 1 with a 90-degree field of view),
// normal +z, its uv (0, 0) at the top-left corner and (1, 1) at the bottom-right, or one
// uv everywhere when `constantUv` is given.
scene::Mesh frameQuad(std::optional<glm::vec2> constantUv = std::nullopt) {
    scene::Mesh mesh;
    const std::array<glm::vec2, 4> corners{{{-1, 1}, {1, 1}, {1, -1}, {-1, -1}}};
    for (const glm::vec2 c : corners) {
        scene::Vertex v{{c, 0.0f}, {0.0f, 0.0f, 1.0f}};
        v.uv = constantUv.value_or(glm::vec2((c.x + 1.0f) / 2.0f, (1.0f - c.y) / 2.0f));
        mesh.vertices.push_back(v);
    }
    mesh.indices = {0, 3, 2, 0, 2, 1};
    return mesh;
}

// `s` lit by one white light along the view axis (N.L = 1), La 0, its only material kd 1
// with texture 0, seen face-on: I = texel.
void faceOnUnlit(scene::Scene& s, const scene::Mesh& mesh) {
    s.meshes = {mesh};
    scene::Material m;
    m.kd = glm::vec3(1.0f);
    m.texture = scene::TextureMap{};
    s.materials = {m};
    s.root = scene::Node{};
    s.root.geometry = {scene::Geometry{0, 0, {}}};
    s.lights = {{scene::Light::Type::Directional, {0.0f, 0.0f, 1.0f}, glm::vec3(1.0f)}};
    s.ambient = glm::vec3(0.0f);
    s.camera = scene::Camera{};
    s.camera.eye = {0.0f, 0.0f, 1.0f};
    s.camera.fovy = 90.0f;
    s.camera.near = 0.5f;
    s.camera.far = 2.0f;
}

constexpr std::array<glm::ivec3, 4> kTexels{{{200, 100, 50}, {30, 60, 90}, {120, 180, 240}, {90, 45, 160}}};

scene::Scene twoByTwo() {
    scene::Texture t;
    t.name = "2x2";
    t.width = t.height = 2;
    for (const glm::ivec3 c : kTexels)
        for (int v : {c.r, c.g, c.b, 255}) t.rgba.push_back(std::uint8_t(v));
    t.srgb = true;  // a colour texture: srgb decodes it
    t.sampler.mag = t.sampler.min = scene::Filter::Nearest;
    t.sampler.mipmaps = false;
    scene::Scene s;
    s.textures = {t};
    faceOnUnlit(s, frameQuad());
    return s;
}

class ColourEncoding : public ValidatedTest {};

TEST_F(ColourEncoding, anUnlitFaceOnTexelIsItsStoredBytesInBothEncodings) {
    const scene::Scene s = twoByTwo();
    const std::array<glm::uvec2, 4> centres{{{16, 16}, {48, 16}, {16, 48}, {48, 48}}};
    for (const ColorEncoding encoding : {ColorEncoding::Linear, ColorEncoding::Srgb}) {
        const Pixels p = renderScene(s, {.color = encoding});
        for (std::size_t i = 0; i < 4; ++i)
            EXPECT_TRUE(near(p.at(centres[i].x, centres[i].y), kTexels[i]))
                << scene::colorEncodingName(encoding) << ", texel " << i;
    }
}

TEST_F(ColourEncoding, aSceneFileIsLinearAndAModelFileSrgbUnlessTold) {
    EXPECT_EQ(scene::Scene{}.color, ColorEncoding::Linear);
    EXPECT_EQ(scenefile::sceneForModel(std::filesystem::path(VKPHONG_TEST_DATA_DIR) / "obj/colours.obj").color,
              ColorEncoding::Srgb);
}

// Issue 20 problem 1: the Cesium logo's green (92, 135, 39) came out (20, 46, 4), its
// linear value written unencoded. Drawn through the corpus model's own texture and
// sampler at that texel's centre, a model file shows the stored bytes.
TEST_F(ColourEncoding, theCesiumLogosGreenIsItsStoredValueInAModelFile) {
    const std::filesystem::path model = "/usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf";
    if (!std::filesystem::exists(model)) GTEST_SKIP() << model << " is absent (Debian's assimp-testmodels)";
    scene::Scene s = scenefile::sceneForModel(model);
    ASSERT_EQ(s.textures.size(), 1u);
    const scene::Texture& logo = s.textures[0];
    const glm::ivec3 green{92, 135, 39};
    std::optional<glm::uvec2> at;
    for (uint32_t i = 0; i < logo.width * logo.height && !at; ++i) {
        const std::uint8_t* t = &logo.rgba[std::size_t(i) * 4];
        if (glm::ivec3(t[0], t[1], t[2]) == green) at = glm::uvec2(i % logo.width, i / logo.width);
    }
    ASSERT_TRUE(at) << "no texel (92, 135, 39) in " << logo.name;
    faceOnUnlit(s, frameQuad((glm::vec2(*at) + 0.5f) / glm::vec2(logo.width, logo.height)));
    ASSERT_EQ(s.color, ColorEncoding::Srgb);
    const Pixels p = renderScene(s, {.width = 8, .height = 8});
    EXPECT_TRUE(near(p.at(4, 4), green)) << "the texel's linear value is (20, 46, 4)";
}

}  // namespace
}  // namespace vkphong::test
