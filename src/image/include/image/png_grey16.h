// 16-bit grey PNGs: the depth and ID images of capture --output-depth / --output-ids
// (docs/cli.md). Samples are host integers here; the file stores them big-endian, as
// PNG does, with tEXt chunks as encodePng writes them.
#pragma once

#include "image/png_file.h"

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace vkphong::image {

// `samples`: width * height values, top row first.
std::vector<uint8_t> encodeGrey16Png(uint32_t width, uint32_t height, std::span<const uint16_t> samples,
                                     std::span<const PngText> text = {});

struct DecodedGrey16 {
    uint32_t width = 0, height = 0;
    std::vector<uint16_t> samples;  // top row first
    std::vector<PngText> text;      // as DecodedPng::text
};

// A 16-bit grey PNG, not interlaced or interlaced; PngReadError for any other layout
// (the samples would need a conversion nobody asked for) or a damaged file.
DecodedGrey16 decodeGrey16Png(std::string_view bytes);

}  // namespace vkphong::image
