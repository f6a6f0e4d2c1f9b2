// The C library's malloc policy that the viewer sets for its process.
#pragma once

#include <cstddef>

namespace vkphong::viewer {

// Requests of at least this many bytes are served by their own mmap and unmapped when
// freed: a swapchain image or render target of lavapipe (malloc'd, 1.4 MiB at
// 800 x 450, 3.5 MiB at 1280 x 720).
inline constexpr std::size_t kMappedAllocationBytes = std::size_t(1) << 20;

// glibc only (elsewhere nothing): fixes malloc's mmap threshold at kMappedAllocationBytes.
// By default glibc raises the threshold to the size of any mmapped block freed (up to
// 32 MiB), so after the first resize the images of a smaller window size come from the
// main heap; each later resize frees them after their replacements are made, and the
// holes, with small allocations placed in them meanwhile, stay resident: over a resize
// soak resident memory grew 1.4 MiB at a time while the bytes in use did not
// (docs/performance.md). Per-frame allocations (lavapipe's largest is 198 KiB) stay
// below the threshold, in the heap; so do the images of windows under about 512 x 512,
// whose holes are as small.
void keepLargeAllocationsMapped();

}  // namespace vkphong::viewer
