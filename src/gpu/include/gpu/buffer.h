// A buffer in host-visible, coherent memory, mapped for its whole life. One kind of
// memory keeps uploads trivial (a write, no staging copy), and on lavapipe all memory is
// host memory anyway; on a discrete GPU a large model would be read across the bus.
#pragma once

#include "gpu/device.h"
#include "gpu/handle.h"

#include <cstddef>
#include <span>

namespace vkphong::gpu {

class Buffer {
public:
    Buffer() = default;
    Buffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage);
    Buffer(Buffer&&) noexcept = default;
    Buffer& operator=(Buffer&&) noexcept = default;

    VkBuffer get() const { return buffer_.get(); }
    VkDeviceSize size() const { return size_; }
    std::byte* data() const { return mapped_; }
    void write(std::span<const std::byte> bytes, VkDeviceSize offset = 0);

private:
    // Declared in dependency order: the buffer is destroyed before its memory.
    UniqueMemory memory_;
    UniqueBuffer buffer_;
    VkDeviceSize size_ = 0;
    std::byte* mapped_ = nullptr;
};

// A buffer holding exactly `bytes`.
Buffer makeBuffer(const Device& device, std::span<const std::byte> bytes, VkBufferUsageFlags usage);

}  // namespace vkphong::gpu
