#include "gpu/commands.h"

#include "gpu/check.h"

#include <cstdint>

namespace vkphong::gpu {

UniqueCommandPool makeCommandPool(const Device& device) {
    VkCommandPoolCreateInfo info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    info.queueFamilyIndex = device.queueFamily();
    VkCommandPool pool;
    VK_CHECK(vkCreateCommandPool(device.get(), &info, nullptr, &pool));
    return UniqueCommandPool(device.get(), pool);
}

VkCommandBuffer allocateCommandBuffer(VkDevice device, VkCommandPool pool) {
    VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    info.commandPool = pool;
    info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    info.commandBufferCount = 1;
    VkCommandBuffer cmd;
    VK_CHECK(vkAllocateCommandBuffers(device, &info, &cmd));
    return cmd;
}

UniqueFence makeFence(VkDevice device, bool signaled) {
    VkFenceCreateInfo info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    info.flags = signaled ? VK_FENCE_CREATE_SIGNALED_BIT : 0;
    VkFence fence;
    VK_CHECK(vkCreateFence(device, &info, nullptr, &fence));
    return UniqueFence(device, fence);
}

UniqueSemaphore makeSemaphore(VkDevice device) {
    VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore semaphore;
    VK_CHECK(vkCreateSemaphore(device, &info, nullptr, &semaphore));
    return UniqueSemaphore(device, semaphore);
}

void beginCommands(VkCommandBuffer cmd) {
    VK_CHECK(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &info));
}

void endCommands(VkCommandBuffer cmd) {
    VK_CHECK(vkEndCommandBuffer(cmd));
}

void submit(const Device& device, VkCommandBuffer cmd, VkFence fence) {
    VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmdInfo.commandBuffer = cmd;
    VkSubmitInfo2 info{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    info.commandBufferInfoCount = 1;
    info.pCommandBufferInfos = &cmdInfo;
    VK_CHECK(vkQueueSubmit2(device.queue(), 1, &info, fence));
}

void waitAndReset(VkDevice device, VkFence fence) {
    VK_CHECK(vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX));
    VK_CHECK(vkResetFences(device, 1, &fence));
}

void submitAndWait(const Device& device, VkCommandBuffer cmd) {
    UniqueFence fence = makeFence(device.get(), false);
    submit(device, cmd, fence.get());
    VkFence handle = fence.get();
    VK_CHECK(vkWaitForFences(device.get(), 1, &handle, VK_TRUE, UINT64_MAX));
}

}  // namespace vkphong::gpu
