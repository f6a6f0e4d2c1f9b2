#include "gpu/memory.h"

#include "io/huge_pages.h"

namespace vkphong::gpu {
namespace {

// Host-visible memory on a CPU driver (lavapipe: every type) is fresh host memory that
// the first draw, clear or copy touches page by page; page faults are what this machine
// class is slowest at (docs/performance.md), so huge pages are asked for before that
// first touch: one fault per 2 MiB instead of 512. (Memory a GPU maps is not the
// kernel's to give huge pages: the advice then does nothing.)
void adviseHugePages(const Device& device, VkDeviceMemory memory, const VkMemoryAllocateInfo& alloc) {
    constexpr VkDeviceSize kHugePage = VkDeviceSize(2) << 20;
    const VkMemoryPropertyFlags flags = device.memoryProperties().memoryTypes[alloc.memoryTypeIndex].propertyFlags;
    if (alloc.allocationSize < kHugePage || !(flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)) return;
    void* mapped = nullptr;
    if (vkMapMemory(device.get(), memory, 0, VK_WHOLE_SIZE, 0, &mapped) != VK_SUCCESS) return;
    io::adviseHugePages(mapped, alloc.allocationSize);
    vkUnmapMemory(device.get(), memory);
}

}  // namespace

UniqueMemory allocateMemory(const Device& device, const VkMemoryRequirements& requirements,
                            VkMemoryPropertyFlags flags) {
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = requirements.size;
    alloc.memoryTypeIndex = device.memoryType(requirements.memoryTypeBits, flags);
    VkDeviceMemory memory;
    VK_CHECK(vkAllocateMemory(device.get(), &alloc, nullptr, &memory));
    adviseHugePages(device, memory, alloc);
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
