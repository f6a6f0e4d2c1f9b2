// A frame drawn in parts, each its own submission (render/frame_parts.h), is the frame
// drawn whole, pixel for pixel: parts cut inside a draw and between draws, one triangle
// a part, multisampled, textured, and frames in flight in a batch's ring.
#include "gpu_environment.h"
#include "material_scene.h"

#include "gpu/check.h"
#include "render/capture.h"
#include "render/capture_ring.h"
#include "render/frame.h"
#include "scenefile/loader.h"
#include "scenefile/model_scene.h"
#include "scene/traverse.h"

#include <cstdint>
#include <limits>

namespace vkphong::test {
namespace {

namespace fs = std::filesystem;

constexpr uint64_t kWhole = std::numeric_limits<uint64_t>::max();

scene::Scene robotArm() { return scenefile::loadScene(fs::path(VKPHONG_SCENES) / "robot_arm.json"); }

void expectPartsEqualWhole(const scene::Scene& scene, RenderRequest request, uint64_t trianglesPerPart,
                           const std::string& what) {
    request.trianglesPerPart = kWhole;
    const Pixels whole = renderScene(scene, request);
    request.trianglesPerPart = trianglesPerPart;
    const Pixels parts = renderScene(scene, request);
    EXPECT_TRUE(whole.rgba == parts.rgba) << what << ", parts of " << trianglesPerPart << " triangles";
}

class FrameParts : public ValidatedTest {};

TEST_F(FrameParts, robotArmInPartsOfAnySizeIsTheWholeFrame) {
    const scene::Scene scene = robotArm();
    RenderRequest request;
    request.width = request.height = 96;
    request.mode = render::ShadingMode::Phong;
    // 1: every triangle its own part; 7 and 13: cuts inside draws and across their ends.
    for (const uint64_t size : {1u, 7u, 13u, 100u}) expectPartsEqualWhole(scene, request, size, "robot_arm");
}

TEST_F(FrameParts, multisampledPartsResolveOnceToTheWholeFrame) {
    RenderRequest request;
    request.samples = 4;
    request.mode = render::ShadingMode::Phong;
    expectPartsEqualWhole(scenefile::loadScene(fs::path(VKPHONG_SCENES) / "phong_gallery.json"), request, 11,
                          "phong_gallery, 4 samples");
}

TEST_F(FrameParts, texturedAndVertexColouredModelsInPartsAreTheWholeFrame) {
    for (const char* file : {"mipmapped_checker.gltf", "vertex_colors.gltf", "strips_and_fans.gltf"}) {
        expectPartsEqualWhole(scenefile::sceneForModel(fs::path(VKPHONG_TEST_DATA_DIR) / "gltf" / file), {}, 1, file);
    }
}

TEST_F(FrameParts, blendedDrawsInPartsKeepTheirBackToFrontOrder) {
    // Three overlapping half-transparent squares listed front first: drawn back to front,
    // the order the renderer works out once per frame and each part follows.
    scene::Material glass = diffuseOnly(glm::vec3(0.8f, 0.3f, 0.1f));
    glass.alphaMode = scene::AlphaMode::Blend;
    glass.alpha = 0.5f;
    scene::Material blue = glass, green = glass;
    blue.kd = glm::vec3(0.1f, 0.3f, 0.9f);
    green.kd = glm::vec3(0.2f, 0.9f, 0.2f);
    const scene::Scene s = squareScene({square(0.0f), square(-0.2f), square(-0.4f)}, {glass, blue, green},
                                       {0.0f, 0.0f, 1.0f}, 0.2f);
    for (const uint64_t size : {1u, 3u, 5u}) expectPartsEqualWhole(s, {}, size, "blended squares");
}

// The part the caller draws itself: the triangles after the last whole part.
TEST_F(FrameParts, theLastPartIsLeftToTheCaller) {
    const scene::Scene scene = robotArm();
    scene::MatrixStack stack;
    const scene::DrawList draws = scene::traverse(scene, scene.parameterValues(), stack);
    render::Renderer renderer(device(), {});
    renderer.setScene(scene);
    const uint64_t total = renderer.primitiveCount(draws);
    ASSERT_GT(total, 20u);
    const shader::FrameUniforms frame = render::prepareFrame(scene, scene::filePose(scene), 1.0f, {}).uniforms;

    render::PartSubmitter whole(device(), total);
    const render::FramePart all = whole.submitLeading(renderer, 0, draws, frame);
    EXPECT_EQ(all.first, 0u);  // one part: nothing submitted, the caller draws everything
    EXPECT_GE(all.end, total);

    render::PartSubmitter sevens(device(), 7);
    const render::FramePart last = sevens.submitLeading(renderer, 0, draws, frame);
    EXPECT_EQ(last.first, (total - 1) / 7 * 7);
    EXPECT_EQ(last.end, total);
    VK_CHECK(vkDeviceWaitIdle(device().get()));
}

// Two frames in flight, each in parts: the ring's frames equal single whole captures.
TEST_F(FrameParts, framesInFlightInPartsAreTheirWholeFrames) {
    scene::Scene scene = robotArm();
    render::RendererConfig config;
    config.extent = {64, 64};
    config.framesInFlight = 2;
    render::Renderer renderer(device(), config);
    renderer.setScene(scene);
    render::CaptureRing ring(device(), renderer, 2, 5);
    render::Capture single(device(), kWhole);
    scene::MatrixStack stack;

    std::vector<float> values = scene.parameterValues();
    std::vector<scene::DrawList> frames;
    for (int i = 0; i < 2; ++i) {
        values[0] += 0.5f;  // a different pose per frame
        frames.push_back(scene::traverse(scene, values, stack));
    }
    const shader::FrameUniforms uniforms = render::prepareFrame(scene, scene::filePose(scene), 1.0f, {}).uniforms;
    for (const scene::DrawList& draws : frames) ring.submit(renderer, draws, uniforms);
    std::vector<std::vector<uint8_t>> inParts;
    for (int i = 0; i < 2; ++i) {
        const std::span<const uint8_t> rgba = ring.collect();
        inParts.emplace_back(rgba.begin(), rgba.end());
    }
    for (int i = 0; i < 2; ++i) {
        single.render(renderer, frames[i], uniforms);
        const std::span<const uint8_t> rgba = single.readback(renderer);
        EXPECT_TRUE(std::vector<uint8_t>(rgba.begin(), rgba.end()) == inParts[i]) << "frame " << i;
    }
    EXPECT_FALSE(inParts[0] == inParts[1]);  // the poses differ: the comparison can fail
}

}  // namespace
}  // namespace vkphong::test
