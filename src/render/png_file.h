// Encodes RGBA8 pixels (top row first) as a PNG, and writes one through io::OutputFile
// (atomic replacement of a regular file; devices, FIFOs and "-" written through).
#pragma once

#include "io/output_file.h"

#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <vector>

namespace vkphong::render {

// The file could not be written (exit status 1).
using WriteError = io::WriteError;

// The PNG file's bytes, in memory.
std::vector<uint8_t> encodePng(uint32_t width, uint32_t height, std::span<const uint8_t> rgba);

void writePng(const std::filesystem::path& path, uint32_t width, uint32_t height,
              std::span<const uint8_t> rgba);

}  // namespace vkphong::render
