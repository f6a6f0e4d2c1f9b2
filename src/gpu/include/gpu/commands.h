// A command pool with resettable buffers, and one-shot submission that waits.
#pragma once

#include "gpu/device.h"
#include "gpu/handle.h"


namespace vkphong::gpu {

UniqueCommandPool makeCommandPool(const Device& device);
VkCommandBuffer allocateCommandBuffer(VkDevice device, VkCommandPool pool);
UniqueFence makeFence(VkDevice device, bool signaled);
UniqueSemaphore makeSemaphore(VkDevice device);

void beginCommands(VkCommandBuffer cmd);
void endCommands(VkCommandBuffer cmd);

// Submits `cmd` (already ended) to the device's queue, to signal `fence` when done.
void submit(const Device& device, VkCommandBuffer cmd, VkFence fence);

// Waits for `fence` to be signalled, then resets it for the next submit.
void waitAndReset(VkDevice device, VkFence fence);

// Submits `cmd` (already ended) to the device's queue and waits for it to finish.
void submitAndWait(const Device& device, VkCommandBuffer cmd);

}  // namespace vkphong::gpu
