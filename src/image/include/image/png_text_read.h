// A PNG's text chunks read from its bytes without decoding the image: tEXt, zTXt
// (inflated) and iTXt (inflated when compressed), in file order, each value at most
// kMaxPngTextBytes. What is left out is said, not dropped silently.
#pragma once

#include "image/png_file.h"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace vkphong::image {

// A text value longer than this (after inflating) is left out: vkphong's own metadata
// is a few KiB, and `info` prints each value on one line.
constexpr std::size_t kMaxPngTextBytes = std::size_t(1) << 20;

struct PngTextChunks {
    std::vector<PngText> text;  // keys and values as bytes, not checked as Latin-1 or UTF-8
    // One for each chunk left out: `zTXt "vkphong.x": its text is over the 1048576-byte
    // limit`, or malformed (no keyword, a compression method other than deflate, data
    // that does not inflate). The key is as in the file: escape it before printing.
    std::vector<std::string> leftOut;
    // Where the chunks stop checking out before IEND (truncated, a bad CRC): the
    // text is what came before. Empty when the file is whole.
    std::string damage;
};

// `png` is a PNG's bytes, signature first.
PngTextChunks readPngText(std::string_view png);

}  // namespace vkphong::image
