// image::encodeGrey16Png and decodeGrey16Png, the depth and ID images' format: samples
// round-trip exactly, are stored big-endian as PNG says (libpng's own RGBA8 conversion
// keeps the high byte), carry their text, and the complete-file check knows the layout.
#include "image/complete_png.h"
#include "image/png_grey16.h"
#include "image/png_read.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace vkphong::image {
namespace {

std::string asText(const std::vector<uint8_t>& bytes) { return {bytes.begin(), bytes.end()}; }

const std::vector<uint16_t> kSamples{0, 1, 255, 256, 0x1234, 0xabcd, 65534, 65535};

TEST(PngGrey16, samplesAndTextRoundTripExactly) {
    const std::vector<PngText> text{{"vkphong.near", "0.5"}, {"vkphong.far", "20"}};
    const DecodedGrey16 png = decodeGrey16Png(asText(encodeGrey16Png(4, 2, kSamples, text)));
    EXPECT_EQ(png.width, 4u);
    EXPECT_EQ(png.height, 2u);
    EXPECT_EQ(png.samples, kSamples);
    ASSERT_EQ(png.text.size(), 2u);
    EXPECT_EQ(png.text[1].key, "vkphong.far");
    EXPECT_EQ(png.text[1].value, "20");
}

TEST(PngGrey16, samplesAreStoredBigEndianSoLibpngsEightBitViewIsTheHighByte) {
    const DecodedPng rgba = decodePng(asText(encodeGrey16Png(4, 2, kSamples)));
    for (std::size_t i = 0; i < kSamples.size(); ++i) {
        EXPECT_EQ(rgba.rgba[4 * i], kSamples[i] >> 8) << i;
        EXPECT_EQ(rgba.rgba[4 * i + 3], 255) << i;
    }
}

TEST(PngGrey16, anEightBitRgbaFileIsRefusedNotConverted) {
    const std::vector<uint8_t> rgba(4 * 4, 7);
    EXPECT_THROW(decodeGrey16Png(asText(encodePng(2, 2, rgba))), PngReadError);
}

TEST(PngGrey16, theCompleteFileCheckTellsTheLayouts) {
    const std::filesystem::path file = std::filesystem::temp_directory_path() / "vkphong_grey16_test.png";
    const std::vector<uint8_t> bytes = encodeGrey16Png(4, 2, kSamples);
    std::FILE* out = std::fopen(file.c_str(), "wb");
    ASSERT_NE(out, nullptr);
    std::fwrite(bytes.data(), 1, bytes.size(), out);
    std::fclose(out);
    EXPECT_TRUE(isCompletePng(file, 4, 2, PngLayout::Grey16));
    EXPECT_FALSE(isCompletePng(file, 4, 2, PngLayout::Rgba8));
    EXPECT_FALSE(isCompletePng(file, 2, 4, PngLayout::Grey16));
    std::filesystem::remove(file);
}

}  // namespace
}  // namespace vkphong::image
