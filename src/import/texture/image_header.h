// An image's size read from its header, before anything is decoded: stb_image's own
// probe gives up on a PNG or JPEG too large for it to decode ("unknown image type"),
// which would hide the size that is the problem.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace vkphong::import {

struct ImageSize {
    std::uint32_t width = 0, height = 0;
};

// The size a PNG's IHDR or a JPEG's first SOF marker gives; nullopt for other bytes or
// a header cut short.
std::optional<ImageSize> pngOrJpegSize(std::string_view bytes);

}  // namespace vkphong::import
