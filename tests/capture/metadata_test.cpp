// The provenance chunks a capture writes: which keys, in which order, and the exact form
// of each value (parameters and shading as compact JSON, the command as a shell line).
#include "capture/metadata.h"

#include "capture/version.h"

#include "gpu/device.h"
#include "gpu/instance.h"

#include <gtest/gtest.h>

namespace vkphong::capture {
namespace {

TEST(Metadata, parametersInFileOrderInShortestForm) {
    EXPECT_EQ(parametersJson({{"theta", 60.0f}, {"phi", 0.1f}, {"psi", -1.5f}}),
              "{\"theta\":60,\"phi\":0.1,\"psi\":-1.5}");
    EXPECT_EQ(parametersJson({}), "{}");
}

TEST(Metadata, shadingNamesItsThreeWords) {
    EXPECT_EQ(shadingJson({}), "{\"mode\":\"diffuse\",\"interpolation\":\"phong\",\"term\":\"all\"}");
    EXPECT_EQ(shadingJson({render::ShadingMode::Blinn, render::Interpolation::Gouraud, render::Term::Emissive}),
              "{\"mode\":\"blinn\",\"interpolation\":\"gouraud\",\"term\":\"ke\"}");
}

TEST(Metadata, theCommandReadsBackInAShell) {
    EXPECT_EQ(shellQuoted({"vkphong", "capture", "--set", "theta=30", "-o", "out/a_1.png"}),
              "vkphong capture --set theta=30 -o out/a_1.png");
    EXPECT_EQ(shellQuoted({"-o", "my frames/a.png", "it's", ""}), "-o 'my frames/a.png' 'it'\\''s' ''");
    EXPECT_EQ(shellQuoted({"$HOME", "a;b"}), "'$HOME' 'a;b'");
}

// On lavapipe: the device and driver chunks come from the device the frame was drawn on.
TEST(Metadata, captureChunksInOrder) {
    const gpu::Instance instance({gpu::validationRequestedByEnvironment(), {}});
    const gpu::Device device(instance, {});
    const CaptureProvenance provenance{"0123abcd", {"vkphong", "capture", "arm.json", "-o", "a b.png"}, 1.25f};
    const std::vector<image::PngText> chunks =
        captureMetadata(provenance, {{"theta", 30.0f}}, {render::ShadingMode::Phong}, device.physical());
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
    EXPECT_EQ(chunks[4].value, "{\"mode\":\"phong\",\"interpolation\":\"phong\",\"term\":\"all\"}");
    EXPECT_EQ(chunks[5].value.rfind("llvmpipe", 0), 0u) << chunks[5].value;
    EXPECT_EQ(chunks[6].value, driverDescription(device.physical()));
    EXPECT_EQ(chunks[6].value.rfind("llvmpipe, Mesa ", 0), 0u) << chunks[6].value;
    EXPECT_EQ(chunks[7].value, "vkphong capture arm.json -o 'a b.png'");
}

}  // namespace
}  // namespace vkphong::capture
