// The provenance chunks that name the device a frame was drawn on, in order with the
// rest: the one capture test that needs a Vulkan device (lavapipe).
#include "capture/metadata.h"

#include "capture/version.h"

#include "gpu/device.h"
#include "gpu/instance.h"

#include <gtest/gtest.h>

namespace vkphong::capture {
namespace {

// On lavapipe: the device and driver chunks come from the device the frame was drawn on.
TEST(Metadata, captureChunksInOrder) {
    const gpu::Instance instance({gpu::validationRequestedByEnvironment(), {}});
    const gpu::Device device(instance, {});
    const CaptureProvenance provenance{"0123abcd", {"vkphong", "capture", "arm.json", "-o", "a b.png"}, 1.25f};
    const std::vector<image::PngText> chunks =
        captureMetadata(provenance, {{"theta", 30.0f}}, {render::ShadingMode::Phong}, scene::ColorEncoding::Linear,
                        device.physical());
    std::vector<std::string> keys;
    for (const image::PngText& chunk : chunks) keys.push_back(chunk.key);
    EXPECT_EQ(keys, (std::vector<std::string>{"Software", "vkphong.scene-sha256", "vkphong.parameters", "vkphong.time",
                                              "vkphong.shading", "vkphong.device", "vkphong.driver",
                                              "vkphong.command"}));
    ASSERT_EQ(chunks.size(), 8u);
    EXPECT_EQ(chunks[0].value, capture::kVersion);
    EXPECT_EQ(chunks[1].value, "0123abcd");
    EXPECT_EQ(chunks[2].value, "{\"theta\":30}");
    EXPECT_EQ(chunks[3].value, "1.25");
    EXPECT_EQ(chunks[4].value, "{\"mode\":\"phong\",\"interpolation\":\"phong\",\"term\":\"all\",\"color\":\"linear\"}");
    EXPECT_EQ(chunks[5].value.rfind("llvmpipe", 0), 0u) << chunks[5].value;
    EXPECT_EQ(chunks[6].value, driverDescription(device.physical()));
    EXPECT_EQ(chunks[6].value.rfind("llvmpipe, Mesa ", 0), 0u) << chunks[6].value;
    EXPECT_EQ(chunks[7].value, "vkphong capture arm.json -o 'a b.png'");
}

}  // namespace
}  // namespace vkphong::capture
