// The one libpng encoder behind encodePng (RGBA8) and encodeGrey16Png (png_grey16.h):
// the same filter, compression and tEXt chunks for both layouts.
#pragma once

#include "image/complete_png.h"
#include "image/png_file.h"

#include <cstdint>
#include <span>
#include <vector>

namespace vkphong::image {

// Rows top first, tightly packed, as PNG stores them (16-bit samples big-endian).
struct RawImage {
    uint32_t width = 0, height = 0;
    PngLayout layout = PngLayout::Rgba8;
    const uint8_t* bytes = nullptr;
};

std::vector<uint8_t> encodeRaw(const RawImage& image, std::span<const PngText> text);

}  // namespace vkphong::image
