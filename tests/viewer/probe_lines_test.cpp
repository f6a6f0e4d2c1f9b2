// The probe's text (viewer/probe_panel.h): the line for each term of
// I = ke + ka La + sum kd Ld max(0, L.N) + specular, and the 8-bit value of the sum.
#include "viewer/probe_panel.h"

#include <gtest/gtest.h>

namespace vkphong::viewer {
namespace {

TEST(ProbeLines, nameTheDrawThenEachTermAndTheClampedSumIn8Bits) {
    ProbeReport r;
    r.pixel = {320, 180};
    r.draw = scene::DrawNames{"world/box", 0, "box", "red"};
    r.lights = 2;
    r.probe.position = {0, 0, 1, 1};
    r.probe.normal = {0, 0, 1, 0};
    r.probe.ke = {0.1f, 0, 0, 0};
    r.probe.ambient = {0.02f, 0.02f, 0.02f, 0};
    r.probe.diffuse[0] = {0.5f, 0.25f, 0, 0};
    r.probe.diffuse[1] = {0.125f, 0, 0, 0};
    r.probe.specular[1] = {0.75f, 0.75f, 0.75f, 0};
    r.probe.sum = {1.595f, 1.02f, 0.77f, 0};
    const std::vector<std::string> lines = probeLines(r);
    const std::vector<std::string> expected{
        "probe (320,180): node world/box, geometry 0, mesh box, material red",
        "  P 0 0 1, N 0 0 1",
        "  ke 0.1 0 0",
        "  ka La 0.02 0.02 0.02",
        "  light 0: diffuse 0.5 0.25 0, specular 0 0 0",
        "  light 1: diffuse 0.125 0 0, specular 0.75 0.75 0.75",
        "  sum 1.595 1.02 0.77 -> 8-bit 255 255 196",  // 0.77 * 255 = 196.35
    };
    EXPECT_EQ(lines, expected);
}

TEST(ProbeLines, theBackgroundIsOneLine) {
    ProbeReport r;
    r.pixel = {3, 4};
    EXPECT_EQ(probeLines(r), std::vector<std::string>{"probe (3,4): background"});
}

TEST(ProbeRgb8, clampsThenEncodesSrgbWhenTheImageIsSrgb) {
    EXPECT_EQ(probeRgb8({-0.5f, 0.5f, 2.0f}, scene::ColorEncoding::Linear), glm::ivec3(0, 128, 255));
    // sRGB(0.5) = 1.055 * 0.5^(1/2.4) - 0.055 = 0.735357: 187.5 -> 188.
    EXPECT_EQ(probeRgb8({0.5f, 0.0f, 1.0f}, scene::ColorEncoding::Srgb), glm::ivec3(188, 0, 255));
}

}  // namespace
}  // namespace vkphong::viewer
