// Textures and vertex colours on the GPU: imported glTF squares drawn face-on (model
// files: the srgb encoding), each pixel checked against kd * texel (sRGB decoded) * Ld *
// N.L + ka * texel * La on the CPU, sRGB-encoded as the target stores it.
#include "gpu_environment.h"

#include "gpu/memory.h"
#include "scenefile/model_scene.h"

#include <algorithm>
#include <cmath>

namespace vkphong::test {
namespace {

std::filesystem::path gltf(const std::string& name) {
    return std::filesystem::path(VKPHONG_TEST_DATA_DIR) / "gltf" / name;
}

// The sRGB transfer function's inverse (IEC 61966-2-1), what an _SRGB format's sampler does.
float srgbToLinear(int byte) {
    const float c = float(byte) / 255.0f;
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

glm::vec3 linear(glm::ivec3 texel) { return {srgbToLinear(texel.r), srgbToLinear(texel.g), srgbToLinear(texel.b)}; }

// What the SRGB target stores for linear I (IEC 61966-2-1): a model file's encoding.
glm::ivec3 toSrgb8(glm::vec3 I) {
    const auto encode = [](float c) {
        c = std::clamp(c, 0.0f, 1.0f);
        return int(std::lround(255.0f * (c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f)));
    };
    return {encode(I.r), encode(I.g), encode(I.b)};
}

// The model alone, lit by one white light from the eye's side (N.L = 1) and ambient La,
// its square (-1..1 in x and y, at z = 0) exactly filling the frame: a 90-degree field
// of view from distance 1.
scene::Scene faceOn(const std::string& file, float La) {
    scene::Scene s = scenefile::sceneForModel(gltf(file));
    s.lights = {{scene::Light::Type::Directional, {0.0f, 0.0f, 1.0f}, glm::vec3(1.0f)}};
    s.ambient = glm::vec3(La);
    s.camera = scene::Camera{};
    s.camera.eye = {0.0f, 0.0f, 1.0f};
    s.camera.fovy = 90.0f;
    s.camera.near = 0.5f;
    s.camera.far = 2.0f;
    return s;
}

class Textures : public ValidatedTest {};

TEST_F(Textures, eachTexelScalesKdAndKaAfterItsSrgbDecode) {
    const scene::Scene s = faceOn("textured_quad.gltf", 0.25f);
    ASSERT_EQ(s.textures.size(), 1u);
    EXPECT_TRUE(s.textures[0].srgb);
    const glm::vec3 kd{0.8f, 0.9f, 1.0f};  // baseColorFactor; ka follows it
    const Pixels p = renderScene(s);
    // make_features.py's QUAD_TEXELS, one per quarter of the frame.
    const std::array<glm::ivec3, 4> texels{{{255, 128, 64}, {200, 100, 50}, {30, 60, 90}, {188, 188, 188}}};
    const std::array<glm::uvec2, 4> centres{{{16, 16}, {48, 16}, {16, 48}, {48, 48}}};
    for (std::size_t i = 0; i < 4; ++i) {
        const glm::vec3 c = kd * linear(texels[i]);
        const glm::ivec3 expected = toSrgb8(c * 1.0f + c * 0.25f);
        EXPECT_TRUE(near(p.at(centres[i].x, centres[i].y), expected)) << "quarter " << i;
    }
    // The decode matters: 128 read as 0.502 would give 0.9 * 0.502 * 1.25 = 0.565 in green.
    EXPECT_EQ(toUnorm8(kd * linear(texels[0]) * 1.25f).g, std::lround(0.9f * 0.2158605f * 1.25f * 255.0f));
}

TEST_F(Textures, mipmapsAverageAFineCheckerboardToItsLinearMean) {
    // 16 checks per pixel across a 4x4-pixel image: only the mip chain, built from
    // linear values, gives the mean 0.5 (level 0 alone gives 0 or 1 per pixel).
    const scene::Scene s = faceOn("mipmapped_checker.gltf", 0.0f);
    const Pixels p = renderScene(s, {.width = 4, .height = 4});
    const glm::ivec3 grey = toSrgb8(glm::vec3(1.0f * 0.5f));  // kd = 1 (no factor), N.L = 1
    for (uint32_t y = 0; y < 4; ++y) {
        for (uint32_t x = 0; x < 4; ++x) EXPECT_TRUE(near(p.at(x, y), grey, 2)) << x << "," << y;
    }
}

TEST_F(Textures, vertexColoursScaleKdAndKaOfTheDefaultMaterial) {
    const scene::Scene s = faceOn("vertex_colors.gltf", 0.25f);
    const glm::vec3 kd(0.8f);  // defaultModelMaterial(); ka follows it
    const Pixels p = renderScene(s);
    const glm::vec3 upperLeft = glm::vec3(255, 128, 64) / 255.0f, lowerRight = glm::vec3(51, 102, 153) / 255.0f;
    EXPECT_TRUE(near(p.at(8, 8), toSrgb8(kd * upperLeft * 1.25f)));
    EXPECT_TRUE(near(p.at(56, 56), toSrgb8(kd * lowerRight * 1.25f)));
}

TEST_F(Textures, gouraudModulatesTheInterpolatedKdTermByTheTexel) {
    // Lit per vertex with no value clamped (kd (Ld + La) = 0.8 kd): kd Ld N.L + ka La
    // per vertex, times the texel.
    scene::Scene s = faceOn("textured_quad.gltf", 0.2f);
    s.lights[0].intensity = glm::vec3(0.6f);
    const Pixels p = renderScene(s, {.interpolation = render::Interpolation::Gouraud});
    const glm::vec3 c = glm::vec3(0.8f, 0.9f, 1.0f) * linear({30, 60, 90});
    EXPECT_TRUE(near(p.at(16, 48), toSrgb8(c * 0.8f)));
    EXPECT_TRUE(near(p.at(48, 16), toSrgb8(glm::vec3(0.8f, 0.9f, 1.0f) * linear({200, 100, 50}) * 0.8f)));
}

// Running out of memory cannot be forced on lavapipe without a validation error, so the
// naming is tested on the wrapper every texture and mesh buffer allocation goes through.
TEST(AllocationNames, anOutOfMemoryVulkanErrorNamesWhatTheAllocationWasFor) {
    const std::string what = "texture 'CesiumLogoFlat.png' (4096 x 4096)";
    const auto failing = [](VkResult result) {
        return [result]() -> int { throw gpu::VulkanError("vkAllocateMemory(device, &alloc, nullptr, &memory)", result); };
    };
    try {
        (void)gpu::allocateFor(what, failing(VK_ERROR_OUT_OF_DEVICE_MEMORY));
        ADD_FAILURE() << "no error";
    } catch (const gpu::OutOfMemoryError& e) {
        EXPECT_STREQ(e.what(), "texture 'CesiumLogoFlat.png' (4096 x 4096): out of device memory");
    }
    EXPECT_EQ(gpu::outOfMemoryMessage("the vertex buffer", VK_ERROR_OUT_OF_HOST_MEMORY),
              "the vertex buffer: out of host memory");
    EXPECT_THROW((void)gpu::allocateFor(what, failing(VK_ERROR_DEVICE_LOST)), gpu::VulkanError);  // not memory: as it was
    EXPECT_EQ(gpu::allocateFor(what, [] { return 7; }), 7);
}

}  // namespace
}  // namespace vkphong::test
