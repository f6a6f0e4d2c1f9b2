// A hint for large buffers written once in full (a file read into memory, a mesh's vertex
// and index lists): page faults are the largest single cost of a large model on this
// machine class (docs/performance.md), and a transparent huge page takes one fault per
// 2 MiB where small pages take 512. Debian's kernels have THP in "madvise" mode, so
// memory gets huge pages only where the program asks.
#pragma once

#include <cstddef>
#include <vector>

namespace vkphong::io {

// Advises huge pages for the 2 MiB-aligned part of the `bytes` at `data`, if that is
// at least one huge page; call it before the memory is first written. Does nothing
// where the kernel has no THP.
void adviseHugePages(const void* data, std::size_t bytes);

// The same for a vector's whole capacity (after reserve()).
template <typename T>
void adviseHugePages(const std::vector<T>& v) {
    adviseHugePages(v.data(), v.capacity() * sizeof(T));
}

}  // namespace vkphong::io
