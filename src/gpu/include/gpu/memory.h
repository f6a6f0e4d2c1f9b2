// Device memory for one buffer or image: the first type that fits with `flags`; and
// what an allocation was for, named when memory runs out.
#pragma once

#include "gpu/check.h"
#include "gpu/device.h"
#include "gpu/handle.h"

#include <stdexcept>
#include <string>

namespace vkphong::gpu {

UniqueMemory allocateMemory(const Device& device, const VkMemoryRequirements& requirements,
                            VkMemoryPropertyFlags flags);

// The device or the host had no memory for what `what()` names.
class OutOfMemoryError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// "WHAT: out of device memory" (or host memory) for those two results; empty for others.
std::string outOfMemoryMessage(const std::string& what, VkResult result);

// "the readback buffer (W x H)": a frame's pixels copied to the host.
std::string readbackBufferName(VkExtent2D extent);

// make(), its out-of-memory VulkanError (vkAllocateMemory's, vkCreateImage's, ...) thrown
// again as an OutOfMemoryError naming `what`: "texture 'wood.png' (4096 x 4096): out of
// device memory" instead of a raw call no user can map to a file.
template <typename Make>
auto allocateFor(const std::string& what, Make&& make) -> decltype(make()) {
    try {
        return make();
    } catch (const VulkanError& e) {
        const std::string message = outOfMemoryMessage(what, e.result());
        if (message.empty()) throw;
        throw OutOfMemoryError(message);
    }
}

}  // namespace vkphong::gpu
