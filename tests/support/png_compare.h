// Reading PNGs back in tests and comparing them pixel by pixel.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vkphong::test {

struct Image {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // empty if the file could not be read
    int channel(int x, int y, int c) const { return rgba[(std::size_t(y) * width + x) * 4 + c]; }
};

Image readPng(const std::string& path);

struct Difference {
    int maxChannel = 0;     // largest per-channel difference
    long pixels = 0;        // pixels differing by more than the tolerance
    int minX = 0, minY = 0, maxX = -1, maxY = -1;  // their bounding box (empty: maxX < minX)
};

// Both images must be the same size.
Difference compare(const Image& a, const Image& b, int tolerance);

// What was drawn on a black background: the pixels whose RGB is not black, their count
// and bounding box (compare() against a black image).
Difference drawnBox(const Image& image);

}  // namespace vkphong::test
