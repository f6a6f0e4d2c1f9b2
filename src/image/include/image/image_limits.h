// The largest image vkphong makes or reads, one number for every place that needs it:
// --width and --height, and the PNGs compare, --ref and info accept (docs/limits.md).
#pragma once

#include <cstdint>

namespace vkphong::image {

// Pixels along either side; lavapipe's maxImageDimension2D. Images read are refused
// above it before their pixels are allocated.
inline constexpr std::uint32_t kMaxImageSide = 16384;

}  // namespace vkphong::image
