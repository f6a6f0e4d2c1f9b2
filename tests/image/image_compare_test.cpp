// image::compareImages against docs/cli.md's rule in closed form: the fraction of pixels in
// which any channel differs by more than T must be at most F. Synthetic images, so the
// counts are known exactly; the boundaries (exactly T, exactly F) are checked both ways.
#include "image/image_compare.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace vkphong::image {
namespace {

// `pixels` grey opaque pixels.
std::vector<uint8_t> flat(std::size_t pixels, uint8_t value = 100) {
    std::vector<uint8_t> rgba(pixels * 4, value);
    for (std::size_t i = 3; i < rgba.size(); i += 4) rgba[i] = 255;
    return rgba;
}

// `base` with channel `channel` of the first `count` pixels raised by `by`.
std::vector<uint8_t> raised(std::vector<uint8_t> base, std::size_t count, int channel, int by) {
    for (std::size_t p = 0; p < count; ++p) base[p * 4 + channel] = uint8_t(base[p * 4 + channel] + by);
    return base;
}

TEST(ImageCompare, identicalImagesAgreeUnderTheDefaultRule) {
    const auto a = flat(12);
    const Comparison c = compareImages(a, a, {});
    EXPECT_TRUE(c.agree);
    EXPECT_EQ(c.pixels, 12u);
    EXPECT_EQ(c.overTolerance, 0u);
    EXPECT_EQ(c.maxDifference, 0);
    EXPECT_EQ(c.meanDifference, 0.0);
}

TEST(ImageCompare, oneStepInOneChannelFailsTheDefaultRule) {
    const auto a = flat(12), b = raised(a, 1, 1, 1);
    const Comparison c = compareImages(a, b, {});
    EXPECT_FALSE(c.agree);
    EXPECT_EQ(c.overTolerance, 1u);
    EXPECT_DOUBLE_EQ(c.fraction, 1.0 / 12.0);
}

TEST(ImageCompare, aDifferenceOfExactlyTPassesAndTPlusOneFails) {
    const auto a = flat(10, 0);  // black, so red can rise by up to 255
    for (const int t : {0, 1, 7, 254}) {
        EXPECT_TRUE(compareImages(a, raised(a, 10, 0, t), {t, 0.0}).agree) << t;
        const Comparison over = compareImages(a, raised(a, 10, 0, t + 1), {t, 0.0});
        EXPECT_FALSE(over.agree) << t;
        EXPECT_EQ(over.overTolerance, 10u) << t;
        EXPECT_EQ(over.maxDifference, t + 1) << t;
    }
}

TEST(ImageCompare, aFractionOfExactlyFPassesAndOneMorePixelFails) {
    const auto a = flat(8);
    EXPECT_TRUE(compareImages(a, raised(a, 2, 2, 50), {0, 0.25}).agree);   // 2/8 = 0.25
    EXPECT_FALSE(compareImages(a, raised(a, 3, 2, 50), {0, 0.25}).agree);  // 3/8
    const auto b = flat(10);
    EXPECT_TRUE(compareImages(b, raised(b, 1, 0, 9), {0, 0.1}).agree);  // 1/10 written as 0.1
    EXPECT_FALSE(compareImages(b, raised(b, 2, 0, 9), {0, 0.1}).agree);
    EXPECT_TRUE(compareImages(b, raised(b, 10, 0, 9), {0, 1.0}).agree);  // F = 1: anything goes
}

TEST(ImageCompare, toleranceAndFractionTogether) {
    // 4 pixels differ by 3, 2 more by 10: with T = 3 only the 2 count.
    const auto a = flat(20);
    const auto b = raised(raised(a, 6, 0, 3), 2, 1, 10);
    const Comparison c = compareImages(a, b, {3, 0.1});
    EXPECT_EQ(c.overTolerance, 2u);
    EXPECT_TRUE(c.agree);  // 2/20 = 0.1
    EXPECT_FALSE(compareImages(a, b, {3, 0.09}).agree);
    EXPECT_EQ(compareImages(a, b, {2, 1.0}).overTolerance, 6u);
}

TEST(ImageCompare, alphaCountsAsAChannel) {
    const auto a = flat(4);
    auto b = a;
    b[3] = 200;  // the first pixel's alpha, 255 before
    const Comparison c = compareImages(a, b, {54, 0.0});
    EXPECT_EQ(c.maxDifference, 55);
    EXPECT_FALSE(c.agree);
    EXPECT_TRUE(compareImages(a, b, {55, 0.0}).agree);
}

TEST(ImageCompare, meanAndMaxAreOfEachPixelsLargestChannelDifference) {
    // Pixel 0: channels differ by 4 and 6 (largest 6); pixel 1 by 2; pixels 2, 3 equal.
    const auto a = flat(4);
    auto b = raised(raised(a, 1, 0, 4), 1, 1, 6);
    b = raised(b, 2, 2, 2);  // pixel 0's blue too (2 < 6), and pixel 1's
    const Comparison c = compareImages(a, b, {});
    EXPECT_EQ(c.maxDifference, 6);
    EXPECT_DOUBLE_EQ(c.meanDifference, (6.0 + 2.0) / 4.0);
    EXPECT_EQ(c.overTolerance, 2u);
    EXPECT_DOUBLE_EQ(c.fraction, 0.5);
}

TEST(ImageCompare, decreasesCountLikeIncreases) {
    const auto a = flat(2, 100), b = flat(2, 90);
    const Comparison c = compareImages(a, b, {9, 0.0});
    EXPECT_EQ(c.maxDifference, 10);
    EXPECT_FALSE(c.agree);
}

TEST(ImageCompare, imagesOfDifferentSizesAreRefused) {
    EXPECT_THROW(compareImages(flat(4), flat(5), {}), std::invalid_argument);
    EXPECT_THROW(differenceImage(flat(4), flat(5)), std::invalid_argument);
}

TEST(ImageCompare, theDifferenceImageIsBlackWhereEqualAndColouredWhereNot) {
    const auto a = flat(3);
    const auto b = raised(raised(a, 1, 0, 1), 2, 1, 0);  // only pixel 0 differs, by 1
    const std::vector<uint8_t> diff = differenceImage(a, b);
    ASSERT_EQ(diff.size(), a.size());
    EXPECT_EQ(std::vector<uint8_t>(diff.begin() + 4, diff.end()), (std::vector<uint8_t>{0, 0, 0, 255, 0, 0, 0, 255}));
    EXPECT_GT(int(diff[0]) + diff[1] + diff[2], 0) << "a difference of 1 must not be black";
    EXPECT_EQ(diff[3], 255);
}

TEST(ImageCompare, theHeatRampRunsBlueRedYellow) {
    uint8_t c[4];
    heatColour(0, c);
    EXPECT_EQ(std::vector<uint8_t>(c, c + 4), (std::vector<uint8_t>{0, 0, 0, 255}));
    heatColour(1, c);
    EXPECT_EQ(std::vector<uint8_t>(c, c + 4), (std::vector<uint8_t>{0, 0, 255, 255}));
    heatColour(128, c);
    EXPECT_EQ(std::vector<uint8_t>(c, c + 4), (std::vector<uint8_t>{255, 0, 0, 255}));
    heatColour(255, c);
    EXPECT_EQ(std::vector<uint8_t>(c, c + 4), (std::vector<uint8_t>{255, 255, 0, 255}));
}

}  // namespace
}  // namespace vkphong::image
