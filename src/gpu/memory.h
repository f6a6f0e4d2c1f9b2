// Device memory for one buffer or image: the first type that fits with `flags`.
#pragma once

#include "device.h"
#include "handle.h"

namespace vkphong::gpu {

UniqueMemory allocateMemory(const Device& device, const VkMemoryRequirements& requirements,
                            VkMemoryPropertyFlags flags);

}  // namespace vkphong::gpu
