// Writes RGBA8 pixels (top row first) as a PNG, atomically: the bytes go to a
// temporary name in the same folder, which is renamed over `path` only once
// complete, so a failure never leaves a partial or stale-looking file behind.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <vector>

namespace vkphong::render {

// The file could not be written (exit status 1).
class WriteError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The PNG file's bytes, in memory.
std::vector<uint8_t> encodePng(uint32_t width, uint32_t height, std::span<const uint8_t> rgba);

// Writes `bytes` to a temporary name beside `path`, then renames it over `path`.
void writeFileAtomically(const std::filesystem::path& path, std::span<const uint8_t> bytes);

void writePng(const std::filesystem::path& path, uint32_t width, uint32_t height,
              std::span<const uint8_t> rgba);

}  // namespace vkphong::render
