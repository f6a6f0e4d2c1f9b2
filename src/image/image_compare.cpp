#include "image/image_compare.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace vkphong::image {
namespace {

int largestChannelDifference(const uint8_t* a, const uint8_t* b) {
    int largest = 0;
    for (int c = 0; c < 4; ++c) largest = std::max(largest, std::abs(int(a[c]) - int(b[c])));
    return largest;
}

void checkSameSize(std::span<const uint8_t> a, std::span<const uint8_t> b) {
    if (a.size() != b.size() || a.size() % 4 != 0)
        throw std::invalid_argument("compareImages: the images differ in size");
}

}  // namespace

Comparison compareImages(std::span<const uint8_t> a, std::span<const uint8_t> b, const CompareRule& rule) {
    checkSameSize(a, b);
    Comparison result;
    result.pixels = a.size() / 4;
    uint64_t sum = 0;
    for (std::size_t i = 0; i < a.size(); i += 4) {
        const int difference = largestChannelDifference(&a[i], &b[i]);
        sum += uint64_t(difference);
        result.maxDifference = std::max(result.maxDifference, difference);
        if (difference > rule.tolerance) ++result.overTolerance;
    }
    if (result.pixels == 0) return result;
    result.meanDifference = double(sum) / double(result.pixels);
    // A division, not F * pixels: when F is written as exactly this fraction, both sides
    // round the same number and compare equal, so "exactly F" passes.
    result.fraction = double(result.overTolerance) / double(result.pixels);
    result.agree = result.fraction <= rule.maxFraction;
    return result;
}

void heatColour(int difference, uint8_t rgba[4]) {
    rgba[3] = 255;
    if (difference <= 0) {
        rgba[0] = rgba[1] = rgba[2] = 0;
        return;
    }
    const int d = std::min(difference, 255);
    if (d <= 128) {  // blue to red
        const int t = (d - 1) * 255 / 127;
        rgba[0] = uint8_t(t), rgba[1] = 0, rgba[2] = uint8_t(255 - t);
    } else {  // red to yellow
        rgba[0] = 255, rgba[1] = uint8_t((d - 128) * 255 / 127), rgba[2] = 0;
    }
}

std::vector<uint8_t> differenceImage(std::span<const uint8_t> a, std::span<const uint8_t> b) {
    checkSameSize(a, b);
    std::vector<uint8_t> image(a.size());
    for (std::size_t i = 0; i < a.size(); i += 4) heatColour(largestChannelDifference(&a[i], &b[i]), &image[i]);
    return image;
}

}  // namespace vkphong::image
