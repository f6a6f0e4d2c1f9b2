#include "gpu/memory.h"

namespace vkphong::gpu {

UniqueMemory allocateMemory(const Device& device, const VkMemoryRequirements& requirements,
                            VkMemoryPropertyFlags flags) {
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = requirements.size;
    alloc.memoryTypeIndex = device.memoryType(requirements.memoryTypeBits, flags);
    VkDeviceMemory memory;
    VK_CHECK(vkAllocateMemory(device.get(), &alloc, nullptr, &memory));
    return UniqueMemory(device.get(), memory);
}

std::string readbackBufferName(VkExtent2D extent) {
    return "the readback buffer (" + std::to_string(extent.width) + " x " + std::to_string(extent.height) + ")";
}

std::string outOfMemoryMessage(const std::string& what, VkResult result) {
    if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY) return what + ": out of device memory";
    if (result == VK_ERROR_OUT_OF_HOST_MEMORY) return what + ": out of host memory";
    return {};
}

}  // namespace vkphong::gpu
