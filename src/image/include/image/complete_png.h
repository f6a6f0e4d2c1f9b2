// Whether a file is a complete PNG frame of the expected size, for --skip-existing: its
// signature, then chunks whose lengths and CRCs are right, IHDR first with this width and
// height (8-bit RGBA as frames are written, or 16-bit grey as depth and ID images are), IEND last and nothing after it, and image
// data that inflates to exactly its rows (the filters are not undone).
#pragma once

#include <cstdint>
#include <filesystem>

namespace vkphong::image {

enum class PngLayout { Rgba8, Grey16 };

bool isCompletePng(const std::filesystem::path& path, uint32_t width, uint32_t height,
                   PngLayout layout = PngLayout::Rgba8);

}  // namespace vkphong::image
