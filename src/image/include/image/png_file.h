// Encodes RGBA8 pixels (top row first) as a PNG, with tEXt chunks (the provenance
// metadata of docs/cli.md), and writes one through io::OutputFile (atomic replacement of a
// regular file; devices, FIFOs and "-" written through).
#pragma once

#include "io/output_file.h"

#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace vkphong::image {

// The file could not be written (exit status 1).
using WriteError = io::WriteError;

// One tEXt chunk: a key of 1..79 Latin-1 characters and its text.
struct PngText {
    std::string key, value;
};

// The PNG file's bytes, in memory. The text goes in tEXt chunks before the image data,
// in the order given; the pixels are encoded the same way with or without it.
std::vector<uint8_t> encodePng(uint32_t width, uint32_t height, std::span<const uint8_t> rgba,
                               std::span<const PngText> text = {});

void writePng(const std::filesystem::path& path, uint32_t width, uint32_t height,
              std::span<const uint8_t> rgba);

}  // namespace vkphong::image
