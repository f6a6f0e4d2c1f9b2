// The comparison rule of `vkphong compare` and `capture --ref` (docs/cli.md): two RGBA8
// images of one size agree when the fraction of pixels in which any channel (alpha too)
// differs by more than T is at most F. Pixels only: metadata never enters.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace vkphong::image {

struct CompareRule {
    int tolerance = 0;         // T, 0..255: a channel may differ by this much
    double maxFraction = 0.0;  // F, 0..1: the share of pixels that may differ by more
};

struct Comparison {
    uint64_t pixels = 0;        // width * height
    uint64_t overTolerance = 0; // pixels in which some channel differs by more than T
    double fraction = 0.0;      // overTolerance / pixels (0 for an empty image)
    double meanDifference = 0;  // mean over pixels of the largest channel difference
    int maxDifference = 0;      // the largest channel difference anywhere
    bool agree = true;          // fraction <= F
};

// `a` and `b` hold the same number of RGBA8 pixels (std::invalid_argument otherwise).
Comparison compareImages(std::span<const uint8_t> a, std::span<const uint8_t> b, const CompareRule& rule);

// The colour for a pixel whose largest channel difference is `difference`: opaque
// black at 0, then a ramp from blue (1) through red (128) to yellow (255), so even a
// difference of one step stands out against the black of equal pixels.
void heatColour(int difference, uint8_t rgba[4]);

// An RGBA8 image of a's size: each pixel heatColour(largest channel difference).
std::vector<uint8_t> differenceImage(std::span<const uint8_t> a, std::span<const uint8_t> b);

}  // namespace vkphong::image
