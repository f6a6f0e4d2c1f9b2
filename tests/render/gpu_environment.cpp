#include "gpu_environment.h"

#include "render/capture.h"
#include "render/frame.h"
#include "scenefile/loader.h"
#include "scene/traverse.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace vkphong::test {
namespace {

std::unique_ptr<gpu::Instance> gInstance;
std::unique_ptr<gpu::Device> gDevice;

class GpuEnvironment : public ::testing::Environment {
public:
    void SetUp() override {
        gInstance = std::make_unique<gpu::Instance>(gpu::InstanceOptions{true, {}});  // validation on
        gDevice = std::make_unique<gpu::Device>(*gInstance, gpu::DeviceOptions{});
    }
    void TearDown() override {
        const int before = gInstance->validationMessages();
        gDevice.reset();  // the layer reports any object still alive here
        EXPECT_EQ(gInstance->validationMessages(), before) << "validation messages at device destruction";
        gInstance.reset();
    }
};

}  // namespace

const gpu::Device& device() { return *gDevice; }
int validationMessages() { return gInstance->validationMessages(); }

glm::ivec3 Pixels::at(uint32_t x, uint32_t y) const {
    const std::size_t i = (std::size_t(y) * width + x) * 4;
    return {rgba.at(i), rgba.at(i + 1), rgba.at(i + 2)};
}

Pixels renderScene(const scene::Scene& scene, const RenderRequest& request) {
    render::RendererConfig config;
    config.extent = {request.width, request.height};
    config.samples = request.samples;
    config.shaders = request.shaders;
    config.leanBuiltins = request.leanBuiltins;
    config.plainMaterials = request.plainMaterials;
    config.encoding = request.color.value_or(scene.color);
    render::Renderer renderer(device(), config);
    renderer.setScene(scene);
    const render::ShadingOptions shading{request.mode, request.interpolation, request.term};
    render::Capture capture(device(), request.trianglesPerPart);
    const render::PreparedFrame frame =
        render::prepareFrame(scene, scene::filePose(scene), float(request.width) / float(request.height), shading);
    capture.render(renderer, frame.draws, frame.uniforms);
    const std::span<const uint8_t> rgba = capture.readback(renderer);
    return {request.width, request.height, {rgba.begin(), rgba.end()}};
}

void forEveryMode(const std::function<void(const RenderRequest&, const std::string&)>& check) {
    for (const auto interpolation :
         {render::Interpolation::Phong, render::Interpolation::Gouraud, render::Interpolation::Flat}) {
        for (std::uint32_t mode = 0; mode < render::kShadingModeCount; ++mode) {
            RenderRequest request;
            request.width = request.height = 96;
            request.interpolation = interpolation;
            request.mode = static_cast<render::ShadingMode>(mode);
            check(request, "interpolation " + std::to_string(std::uint32_t(interpolation)) + ", mode " +
                               std::to_string(mode));
        }
    }
}

Pixels renderJson(const std::string& json, const RenderRequest& request) {
    return renderScene(scenefile::parseScene(json, "test.json"), request);
}

glm::vec3 phongDiffuse(const scene::Material& m, const scene::Scene& s, glm::vec3 N) {
    glm::vec3 I = m.ke + m.ka * s.ambient;
    for (const scene::Light& light : s.lights) I += m.kd * light.intensity * std::max(0.0f, glm::dot(light.toLight, N));
    return I;
}

glm::ivec3 toUnorm8(glm::vec3 I) {
    const glm::vec3 c = glm::clamp(I, 0.0f, 1.0f) * 255.0f;
    return {int(std::lround(c.r)), int(std::lround(c.g)), int(std::lround(c.b))};
}

::testing::AssertionResult near(glm::ivec3 actual, glm::ivec3 expected, int tolerance) {
    const glm::ivec3 d = glm::abs(actual - expected);
    if (d.r <= tolerance && d.g <= tolerance && d.b <= tolerance) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "got (" << actual.r << ", " << actual.g << ", " << actual.b
                                         << "), expected (" << expected.r << ", " << expected.g << ", "
                                         << expected.b << ") within " << tolerance;
}

}  // namespace vkphong::test

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    ::testing::AddGlobalTestEnvironment(new vkphong::test::GpuEnvironment);
    return RUN_ALL_TESTS();
}
