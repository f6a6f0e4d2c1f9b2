// One Vulkan instance (validation on) and device for the whole render test binary,
// a way to render a scene given as JSON text, and the CPU side of the equation.
#pragma once

#include "gpu/device.h"
#include "gpu/instance.h"
#include "render/frame_parts.h"
#include "render/renderer.h"
#include "render/shading.h"
#include "scene/scene.h"

#include <filesystem>
#include <functional>
#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <string>
#include <unistd.h>
#include <vector>

namespace vkphong::test {

const gpu::Device& device();
int validationMessages();

struct Pixels {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;  // top row first
    glm::ivec3 at(uint32_t x, uint32_t y) const;  // (r, g, b) of column x, row y
    glm::ivec3 center() const { return at(width / 2, height / 2); }
};

struct RenderRequest {
    uint32_t width = 64, height = 64;
    render::ShadingMode mode = render::ShadingMode::Diffuse;
    uint32_t samples = 1;
    render::Interpolation interpolation = render::Interpolation::Phong;
    render::Term term = render::Term::All;
    render::ShaderCode shaders = render::builtinShaders();
    bool leanBuiltins = true;  // RendererConfig::leanBuiltins
    bool plainMaterials = false;  // RendererConfig::plainMaterials: vertex-fed where it can be
    uint64_t trianglesPerPart = render::kTrianglesPerPart;  // render/frame_parts.h
    std::optional<scene::ColorEncoding> color;  // --color; none: the scene's, as capture does
};

// Calls `check` with a 96 x 96 request in every interpolation and shading mode, and a
// name for it ("interpolation I, mode M").
void forEveryMode(const std::function<void(const RenderRequest&, const std::string&)>& check);

Pixels renderJson(const std::string& json, const RenderRequest& request = {});
Pixels renderScene(const scene::Scene& scene, const RenderRequest& request = {});

// The lecture's equation on the CPU, per RGB channel, for unit N:
// I = ke + ka La + sum kd Ld max(0, L.N), then what the UNORM target stores.
glm::vec3 phongDiffuse(const scene::Material& m, const scene::Scene& s, glm::vec3 N);
glm::ivec3 toUnorm8(glm::vec3 I);

// Passes when every channel is within `tolerance` of `expected` (1/255 by default).
::testing::AssertionResult near(glm::ivec3 actual, glm::ivec3 expected, int tolerance = 1);

// Fails the running test if the validation layer reported anything during it.
class ValidatedTest : public ::testing::Test {
protected:
    void SetUp() override { before_ = validationMessages(); }
    void TearDown() override { EXPECT_EQ(validationMessages(), before_) << "validation messages"; }

private:
    int before_ = 0;
};

// A ValidatedTest with a fresh temporary folder of its own, removed afterwards.
class TempDirTest : public ValidatedTest {
protected:
    std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                ("vkphong-test-" + std::to_string(::getpid()) + "-" +
                                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
    void SetUp() override {
        ValidatedTest::SetUp();
        std::filesystem::create_directories(dir);
    }
    void TearDown() override {
        std::filesystem::remove_all(dir);
        ValidatedTest::TearDown();
    }
};

}  // namespace vkphong::test
