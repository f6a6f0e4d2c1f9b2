// The copies around a swapchain image: the renderer's target copied into it (a plain
// copy when the formats match, else a blit, which swizzles RGBA to BGRA exactly for
// 8-bit UNORM), and, for
// --screenshot, the finished image back to a host buffer.
#pragma once

#include "gpu/buffer.h"
#include "gpu/device.h"

#include <vector>

namespace vkphong::app {

class SwapchainCopy {
public:
    explicit SwapchainCopy(const gpu::Device& device) : device_(device) {}

    // `source` in TRANSFER_SRC_OPTIMAL; leaves `image` in COLOR_ATTACHMENT_OPTIMAL.
    void toSwapchain(VkCommandBuffer cmd, VkImage source, VkFormat sourceFormat, VkImage image, VkFormat format,
                     VkExtent2D extent) const;
    // `image` in PRESENT_SRC_KHR, and back there after the copy to the host buffer.
    void toHost(VkCommandBuffer cmd, VkImage image, VkExtent2D extent);

    uint32_t width() const { return extent_.width; }
    uint32_t height() const { return extent_.height; }
    // The last copied frame as RGBA8, top row first (BGRA formats swapped back).
    std::vector<uint8_t> rgba(VkFormat format) const;

private:
    const gpu::Device& device_;
    gpu::Buffer host_;
    VkExtent2D extent_{};
};

}  // namespace vkphong::app
