// Whether a file is a complete PNG of the expected size, for --skip-existing: its
// signature, then chunks whose lengths and CRCs are right, IHDR first with this width and
// height, IEND last and nothing after it. Reads the file; never decodes the pixels.
#pragma once

#include <cstdint>
#include <filesystem>

namespace vkphong::batch {

bool isCompletePng(const std::filesystem::path& path, uint32_t width, uint32_t height);

}  // namespace vkphong::batch
