// VK_CHECK: always on (also in Release). A failing call throws gpu::VulkanError
// naming the call and its VkResult.
#pragma once

#include <stdexcept>
#include <string>
#include <vulkan/vulkan.h>

namespace vkphong::gpu {

const char* resultName(VkResult result);

class VulkanError : public std::runtime_error {
public:
    VulkanError(const char* call, VkResult result);
    VkResult result() const { return result_; }

private:
    VkResult result_;
};

}  // namespace vkphong::gpu

#define VK_CHECK(call)                                               \
    do {                                                             \
        VkResult vk_check_result_ = (call);                          \
        if (vk_check_result_ != VK_SUCCESS)                          \
            throw ::vkphong::gpu::VulkanError(#call, vk_check_result_); \
    } while (0)
