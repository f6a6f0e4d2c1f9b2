// The depth and ID images' numbers (capture/instrument_outputs.h), without a device: the
// depth formula with its clamps and background, the far plane chosen when the camera's is
// not finite, the IDs, the 16-bit limit on draws, and the legend's exact text.
#include "capture/instrument_outputs.h"

#include "capture/errors.h"

#include "scene/draw_names.h"
#include "scene/matrix_stack.h"
#include "scenefile/loader.h"

#include <gtest/gtest.h>

#include <bit>
#include <limits>

namespace vkphong::capture {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

glm::uvec2 at(uint32_t id, float depth) { return {id, std::bit_cast<uint32_t>(depth)}; }
const glm::uvec2 kBackground = at(0, kInf);

TEST(DepthSamples, theFormulaClampedWithTheBackgroundAtFar) {
    // near 1, far 20: 65535 (z - 1) / 19 rounded; below near 0, beyond far 65535.
    const std::vector<glm::uvec2> pixels{at(1, 9.0f), at(1, 1.0f), at(1, 20.0f), at(2, 0.5f), at(2, 25.0f),
                                         kBackground, at(1, 1.0f + 19.0f * 0.75f / 65535.0f)};
    const std::vector<uint16_t> samples = depthSamples(pixels, {1.0f, 20.0f});
    EXPECT_EQ(samples, (std::vector<uint16_t>{27594, 0, 65535, 0, 65535, 65535, 1}));
}

TEST(DepthRange, theCamerasPlanesOrTheDeepestDrawnWhereFarIsInfinite) {
    const std::vector<glm::uvec2> pixels{at(1, 3.0f), at(2, 7.5f), kBackground};
    EXPECT_EQ(depthRange(0.5f, 40.0f, pixels).far, 40.0f);
    EXPECT_EQ(depthRange(0.5f, kInf, pixels).near, 0.5f);
    EXPECT_EQ(depthRange(0.5f, kInf, pixels).far, 7.5f);
    EXPECT_EQ(depthRange(0.5f, kInf, std::vector<glm::uvec2>{kBackground}).far, 1.5f);  // nothing drawn
}

TEST(IdSamples, theDrawIndexPlusOneAndZeroForBackground) {
    const std::vector<glm::uvec2> pixels{kBackground, at(1, 2.0f), at(65535, 2.0f)};
    EXPECT_EQ(idSamples(pixels), (std::vector<uint16_t>{0, 1, 65535}));
}

TEST(IdCapacity, sixtyFiveThousandFiveHundredThirtyFiveDrawsFitOneMoreIsRefused) {
    EXPECT_NO_THROW(checkIdCapacity(65535));
    try {
        checkIdCapacity(65536);
        FAIL() << "65536 draws accepted";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("65536 draws"), std::string::npos) << e.what();
    }
}

TEST(LegendPath, theIdImagesNameWithJsonForItsExtension) {
    EXPECT_EQ(legendPath("out/i_07.png"), "out/i_07.json");
    EXPECT_EQ(legendPath("ids"), "ids.json");
    EXPECT_EQ(legendPath("a.b/ids.png"), "a.b/ids.json");
}

TEST(IdLegend, oneLineADrawNamedAsInspectNamesIt) {
    const scene::Scene scene = scenefile::parseScene(R"({"format": "vkphong-scene/1", "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]},
      "materials": {"red": {"kd": [1, 0, 0]}},
      "root": {"name": "world", "children": [
        {"name": "arm", "geometry": [{"mesh": "box", "material": "red"}, {"mesh": "sphere", "material": "red"}]},
        {"geometry": [{"mesh": "box", "material": "red"}]}]}})",
                                                     "scene.json");
    scene::MatrixStack stack;
    const scene::DrawList draws = scene::traverse(scene, {}, stack);
    EXPECT_EQ(idLegendJson(scene, scene::nodePaths(scene.root), draws),
              "{\"background\": 0, \"ids\": [\n"
              "  {\"index\":1,\"draw\":0,\"node\":\"world/arm\",\"geometry\":0,\"mesh\":\"box\",\"material\":\"red\"},\n"
              "  {\"index\":2,\"draw\":1,\"node\":\"world/arm\",\"geometry\":1,\"mesh\":\"sphere\",\"material\":\"red\"},\n"
              "  {\"index\":3,\"draw\":2,\"node\":\"world/#1\",\"geometry\":0,\"mesh\":\"box\",\"material\":\"red\"}\n"
              "]}\n");
    EXPECT_EQ(idLegendJson(scene, scene::nodePaths(scene.root), {}), "{\"background\": 0, \"ids\": []}\n");
}

}  // namespace
}  // namespace vkphong::capture
