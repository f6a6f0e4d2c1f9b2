#include "swapchain_copy.h"

#include "gpu/image.h"

#include <utility>

namespace vkphong::app {

void SwapchainCopy::toSwapchain(VkCommandBuffer cmd, VkImage source, VkFormat sourceFormat, VkImage image,
                                VkFormat format, VkExtent2D extent) const {
    // UNDEFINED: the old contents are overwritten whole. The stage matches the
    // acquire semaphore's wait stage, so the blit waits for the image to be ours.
    gpu::transition(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                    {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, 0, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                     VK_ACCESS_2_TRANSFER_WRITE_BIT});
    if (sourceFormat == format) {
        // A plain copy: on lavapipe ~10x cheaper than the blit, which runs a shader.
        VkImageCopy region{};
        region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.extent = {extent.width, extent.height, 1};
        vkCmdCopyImage(cmd, source, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                       1, &region);
    } else {
        const VkOffset3D corner{int32_t(extent.width), int32_t(extent.height), 1};
        VkImageBlit region{};
        region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.srcOffsets[1] = corner;
        region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.dstOffsets[1] = corner;
        vkCmdBlitImage(cmd, source, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                       1, &region, VK_FILTER_NEAREST);
    }
    gpu::transition(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                    {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
}

void SwapchainCopy::toHost(VkCommandBuffer cmd, VkImage image, VkExtent2D extent) {
    const VkDeviceSize size = VkDeviceSize(extent.width) * extent.height * 4;
    // Sizes change only after a swapchain recreation, which waits for the device.
    if (host_.size() != size) host_ = gpu::Buffer(device_, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    extent_ = extent;
    gpu::transition(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                    {VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
    gpu::copyToHost(cmd, image, extent, host_.get());
    gpu::transition(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                    {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                     VK_PIPELINE_STAGE_2_COPY_BIT, 0, VK_PIPELINE_STAGE_2_NONE, 0});
}

std::vector<uint8_t> SwapchainCopy::rgba(VkFormat format) const {
    const auto* bytes = reinterpret_cast<const uint8_t*>(host_.data());
    std::vector<uint8_t> out(bytes, bytes + host_.size());
    const bool bgra = format == VK_FORMAT_B8G8R8A8_UNORM || format == VK_FORMAT_B8G8R8A8_SRGB;
    if (bgra)
        for (std::size_t i = 0; i < out.size(); i += 4) std::swap(out[i], out[i + 2]);
    return out;
}

}  // namespace vkphong::app
