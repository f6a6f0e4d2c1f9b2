// image::encodePng's tEXt chunks and image::decodePng: text round-trips, the pixels
// do not depend on it, and what is not a PNG is refused with a clear message.
#include "image/png_file.h"
#include "image/png_read.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace vkphong::image {
namespace {

std::vector<uint8_t> gradient(uint32_t width, uint32_t height) {
    std::vector<uint8_t> rgba(std::size_t(width) * height * 4);
    for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = uint8_t(i * 7 % 251);
    return rgba;
}

std::string asText(const std::vector<uint8_t>& bytes) { return {bytes.begin(), bytes.end()}; }

TEST(PngText, textRoundTripsInOrderAndThePixelsStayTheSame) {
    const auto rgba = gradient(5, 3);
    const std::vector<PngText> text{{"Software", "vkphong 9.9"}, {"vkphong.command", "vkphong capture 'a b'.json"}};
    const DecodedPng png = decodePng(asText(encodePng(5, 3, rgba, text)));
    EXPECT_EQ(png.width, 5u);
    EXPECT_EQ(png.height, 3u);
    EXPECT_EQ(png.rgba, rgba);
    ASSERT_EQ(png.text.size(), 2u);
    EXPECT_EQ(png.text[0].key, "Software");
    EXPECT_EQ(png.text[0].value, "vkphong 9.9");
    EXPECT_EQ(png.text[1].key, "vkphong.command");
    EXPECT_EQ(png.text[1].value, "vkphong capture 'a b'.json");
}

TEST(PngText, withoutTextThereAreNoTextChunks) {
    const auto bytes = encodePng(4, 4, gradient(4, 4));
    EXPECT_EQ(asText(bytes).find("tEXt"), std::string::npos);
    EXPECT_TRUE(decodePng(asText(bytes)).text.empty());
}

TEST(PngText, textIsWrittenAsTextChunks) {
    const auto bytes = asText(encodePng(2, 2, gradient(2, 2), std::vector<PngText>{{"vkphong.time", "0"}}));
    EXPECT_NE(bytes.find(std::string("tEXtvkphong.time\0" "0", 18)), std::string::npos);
}

TEST(PngText, aBadKeyIsRefused) {
    EXPECT_THROW(encodePng(1, 1, gradient(1, 1), std::vector<PngText>{{"", "x"}}), std::invalid_argument);
    EXPECT_THROW(encodePng(1, 1, gradient(1, 1), std::vector<PngText>{{std::string(80, 'k'), "x"}}),
                 std::invalid_argument);
}

TEST(PngRead, notAPngIsSaidToBeNone) {
    try {
        decodePng("{\"format\": \"vkphong-scene/1\"}");
        FAIL() << "no error";
    } catch (const PngReadError& e) {
        EXPECT_STREQ(e.what(), "not a PNG file (no PNG signature)");
    }
}

TEST(PngRead, aTruncatedPngIsRefused) {
    const std::string bytes = asText(encodePng(16, 16, gradient(16, 16)));
    EXPECT_THROW(decodePng(bytes.substr(0, bytes.size() / 2)), PngReadError);
    EXPECT_THROW(decodePng(bytes.substr(0, 12)), PngReadError);
}

}  // namespace
}  // namespace vkphong::image
