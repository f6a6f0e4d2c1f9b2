// Reading a PNG back (compare, capture --ref, info FILE.png): any PNG libpng decodes,
// converted to RGBA8 top row first (palette and grey expanded, 16-bit channels cut to
// their high byte, an opaque alpha added where there is none), and its tEXt chunks.
#pragma once

#include "png_file.h"

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace vkphong::render {

// Not a PNG, or a PNG libpng refuses (corrupt, truncated, larger than the limit):
// bad input, exit status 2. The message names the file when readPng made it.
class PngReadError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Images wider or taller than this are refused before their pixels are allocated: it is
// the largest image vkphong renders (--width, --height).
constexpr uint32_t kMaxPngSide = 16384;

struct DecodedPng {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;    // width * height * 4
    std::vector<PngText> text;    // tEXt (and zTXt, iTXt) chunks, in file order
};

DecodedPng decodePng(std::string_view bytes);

// The file read by io::readInputFile (a regular file within the input limit), decoded.
// Throws io::InputFileError or PngReadError, both naming `path` as given.
DecodedPng readPng(const std::filesystem::path& path);

}  // namespace vkphong::render
