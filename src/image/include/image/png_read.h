// Reading a PNG back (compare, capture --ref, info FILE.png): the size from its header,
// checked before anything is decoded; then any PNG libpng decodes, converted to RGBA8
// top row first (palette and grey expanded, 16-bit channels cut to their high byte, an
// opaque alpha added where there is none), and its text chunks (png_text_read.h).
#pragma once

#include "image/image_limits.h"
#include "image/png_file.h"

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace vkphong::image {

// Not a PNG, or a PNG libpng refuses (corrupt, truncated, larger than the limit):
// bad input, exit status 2. The message names the file when readPng made it.
class PngReadError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct PngSize {
    uint32_t width = 0, height = 0;
};

// The size in the IHDR chunk that must follow the signature. PngReadError when there is
// no signature or IHDR, or a side is over image::kMaxImageSide ("60000 x 10 pixels: over the
// 16384-pixel limit of a side").
PngSize pngHeaderSize(std::string_view bytes);

struct DecodedPng {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;    // width * height * 4
    std::vector<PngText> text;    // tEXt, zTXt and iTXt chunks, in file order (readPngText)
};

DecodedPng decodePng(std::string_view bytes);

// A PNG file read by io::readInputFile (a regular file within the input limit), its
// header checked, not yet decoded: so two sizes can be compared before either image
// costs memory.
struct PngFile {
    std::filesystem::path path;
    std::string bytes;
    PngSize size;
};
PngFile openPng(const std::filesystem::path& path);
DecodedPng decodePng(const PngFile& file);

// openPng, then decodePng. Each throws io::InputFileError or PngReadError, both naming
// `path` as given.
DecodedPng readPng(const std::filesystem::path& path);

}  // namespace vkphong::image
