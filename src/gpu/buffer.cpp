#include "gpu/buffer.h"

#include "gpu/check.h"
#include "gpu/memory.h"

#include <cstring>
#include <stdexcept>

namespace vkphong::gpu {

Buffer::Buffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage) : size_(size) {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkBuffer buffer;
    VK_CHECK(vkCreateBuffer(device.get(), &info, nullptr, &buffer));
    buffer_ = UniqueBuffer(device.get(), buffer);

    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device.get(), buffer, &req);
    memory_ = allocateMemory(device, req, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    VK_CHECK(vkBindBufferMemory(device.get(), buffer, memory_.get(), 0));
    void* mapped = nullptr;
    VK_CHECK(vkMapMemory(device.get(), memory_.get(), 0, VK_WHOLE_SIZE, 0, &mapped));
    mapped_ = static_cast<std::byte*>(mapped);
}

void Buffer::write(std::span<const std::byte> bytes, VkDeviceSize offset) {
    if (offset + bytes.size() > size_) throw std::out_of_range("Buffer::write past the end");
    std::memcpy(mapped_ + offset, bytes.data(), bytes.size());
}

Buffer makeBuffer(const Device& device, std::span<const std::byte> bytes, VkBufferUsageFlags usage) {
    Buffer buffer(device, bytes.empty() ? 16 : bytes.size(), usage);
    buffer.write(bytes);
    return buffer;
}

}  // namespace vkphong::gpu
