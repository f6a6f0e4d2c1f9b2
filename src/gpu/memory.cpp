#include "memory.h"

#include "check.h"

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

}  // namespace vkphong::gpu
