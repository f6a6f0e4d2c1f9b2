// The swapchain: images the viewer copies the renderer's target into and presents.
// Recreated on resize and when presentation reports it out of date.
#pragma once

#include "gpu/device.h"
#include "gpu/handle.h"

#include <span>
#include <vector>
#include <vulkan/vulkan.h>

namespace vkphong::platform {

// Prefers an 8-bit UNORM format, so the window shows exactly the bytes `capture`
// writes (lavapipe under X lists B8G8R8A8_SRGB first: taking it would gamma-encode).
VkSurfaceFormatKHR chooseSurfaceFormat(std::span<const VkSurfaceFormatKHR> formats);

// FIFO (vsync) unless `vsync` is false: then MAILBOX, else IMMEDIATE, else FIFO.
VkPresentModeKHR choosePresentMode(std::span<const VkPresentModeKHR> modes, bool vsync);

const char* formatName(VkFormat format);

class Swapchain {
public:
    Swapchain(const gpu::Device& device, VkSurfaceKHR surface, VkExtent2D wanted, bool vsync);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    // Recreates for a new size; the device must be idle.
    void recreate(VkExtent2D wanted);

    VkSwapchainKHR get() const { return swapchain_; }
    VkFormat format() const { return format_.format; }
    VkExtent2D extent() const { return extent_; }
    uint32_t minImageCount() const { return minImageCount_; }
    const std::vector<VkImage>& images() const { return images_; }
    const std::vector<gpu::UniqueImageView>& views() const { return views_; }

private:
    void create(VkExtent2D wanted, VkSwapchainKHR old);

    const gpu::Device& device_;
    VkSurfaceKHR surface_;
    VkSurfaceFormatKHR format_{};
    VkPresentModeKHR presentMode_ = VK_PRESENT_MODE_FIFO_KHR;
    VkExtent2D extent_{};
    uint32_t minImageCount_ = 0;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    std::vector<VkImage> images_;
    std::vector<gpu::UniqueImageView> views_;
};

}  // namespace vkphong::platform
