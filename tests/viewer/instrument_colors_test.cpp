// The depth and ID views' colours (viewer/instrument_colors.h), the values that
// shaders/instrument_view.frag writes and the viewer tests expect in screenshots.
#include "viewer/instrument_colors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <tuple>

namespace vkphong::viewer {
namespace {

TEST(IdColor, isTheMurmurFinaliserOfTheIndexPlusOneKeptAwayFromBlack) {
    // h = murmur3 fmix32-like of (i + 1) * 0x9E3779B1, each byte b as 55 + b % 201.
    EXPECT_EQ(idColor(0), glm::ivec3(181, 216, 67));
    EXPECT_EQ(idColor(1), glm::ivec3(219, 93, 234));
    EXPECT_EQ(idColor(2), glm::ivec3(97, 179, 60));
}

TEST(IdColor, theFirstThousandDrawsHaveDistinctColoursNoneNearBlack) {
    std::set<std::tuple<int, int, int>> seen;
    for (std::uint32_t i = 0; i < 1000; ++i) {
        const glm::ivec3 c = idColor(i);
        for (int k = 0; k < 3; ++k) {
            EXPECT_GE(c[k], 55) << i;
            EXPECT_LE(c[k], 255) << i;
        }
        seen.insert({c.r, c.g, c.b});
    }
    EXPECT_EQ(seen.size(), 1000u);
}

TEST(DepthGrey, nearIsWhiteFarBlackLinearInBetweenAndTheBackgroundBlack) {
    const DepthRange range{2.0f, 6.0f};
    EXPECT_EQ(depthGrey(2.0f, range), 255);
    EXPECT_EQ(depthGrey(6.0f, range), 0);
    EXPECT_EQ(depthGrey(3.0f, range), 191);  // round(255 * 0.75) = round(191.25)
    EXPECT_EQ(depthGrey(4.0f, range), 128);  // round(127.5) upwards
    EXPECT_EQ(depthGrey(1.0f, range), 255);  // clamped
    EXPECT_EQ(depthGrey(9.0f, range), 0);
    EXPECT_EQ(depthGrey(std::nullopt, range), 0);
    EXPECT_EQ(depthGrey(std::numeric_limits<float>::infinity(), range), 0);
}

TEST(DepthRange, isTheBoundingSphereAlongTheViewAxisWithinNearAndFar) {
    const DepthRange inside = depthRange(5.0f, 1.5f, 0.1f, 100.0f);
    EXPECT_FLOAT_EQ(inside.near, 3.5f);
    EXPECT_FLOAT_EQ(inside.far, 6.5f);
    const DepthRange clipped = depthRange(5.0f, 10.0f, 0.1f, 12.0f);  // the eye inside the sphere
    EXPECT_FLOAT_EQ(clipped.near, 0.1f);
    EXPECT_FLOAT_EQ(clipped.far, 12.0f);
    const DepthRange behind = depthRange(-20.0f, 1.0f, 0.1f, 100.0f);
    EXPECT_FLOAT_EQ(behind.near, 0.1f);
    EXPECT_FLOAT_EQ(behind.far, 100.0f);
    const DepthRange nothing = depthRange(std::nullopt, 0.0f, 0.5f, 50.0f);
    EXPECT_FLOAT_EQ(nothing.near, 0.5f);
    EXPECT_FLOAT_EQ(nothing.far, 50.0f);
}

}  // namespace
}  // namespace vkphong::viewer
