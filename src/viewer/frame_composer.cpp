#include "viewer/frame_composer.h"

#include "gpu/image.h"
#include "gpu/memory.h"

#include <utility>

namespace vkphong::viewer {
namespace {

// How the image is used in each layout of the sequence: the barrier into the next
// layout waits for the previous use's stage and writes.
struct Use {
    VkImageLayout layout;
    VkPipelineStageFlags2 stage;
    VkAccessFlags2 access;
};

constexpr Use kCopiedInto{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                          VK_ACCESS_2_TRANSFER_WRITE_BIT};
constexpr Use kDrawnOn{VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
constexpr Use kCopiedFrom{VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                          VK_ACCESS_2_TRANSFER_READ_BIT};
constexpr Use kPresented{VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_NONE, 0};

// The format with the same bytes per texel that a plain copy keeps: SRGB as its UNORM twin.
VkFormat bytesOf(VkFormat format) {
    if (format == VK_FORMAT_B8G8R8A8_SRGB) return VK_FORMAT_B8G8R8A8_UNORM;
    if (format == VK_FORMAT_R8G8B8A8_SRGB) return VK_FORMAT_R8G8B8A8_UNORM;
    return format;
}

void move(VkCommandBuffer cmd, VkImage image, const Use& from, const Use& to) {
    gpu::transition(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                    {from.layout, to.layout, from.stage, from.access, to.stage, to.access});
}

}  // namespace

void FrameComposer::record(VkCommandBuffer cmd, VkImage source, VkFormat sourceFormat, const ComposeTarget& target,
                           ImguiLayer* ui, bool readback) {
    // UNDEFINED: the old contents are overwritten whole. The stage matches the acquire
    // semaphore's wait stage, so the copy waits for the image to be ours.
    move(cmd, target.image, {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, 0}, kCopiedInto);
    copyIn(cmd, source, sourceFormat, target);
    finish(cmd, target, true, ui, readback);
}

void FrameComposer::recordDrawn(VkCommandBuffer cmd, const ComposeTarget& target, ImguiLayer* ui, bool readback) {
    finish(cmd, target, false, ui, readback);
}

void FrameComposer::finish(VkCommandBuffer cmd, const ComposeTarget& target, bool copiedIn, ImguiLayer* ui,
                           bool readback) {
    Use last = copiedIn ? kCopiedInto : kDrawnOn;
    if (ui) {
        move(cmd, target.image, last, kDrawnOn);
        ui->record(cmd, target.index, target.extent);
        last = kDrawnOn;
    }
    if (readback) {
        move(cmd, target.image, last, kCopiedFrom);
        copyToHost(cmd, target);
        last = kCopiedFrom;
    }
    move(cmd, target.image, last, kPresented);
}

void FrameComposer::copyIn(VkCommandBuffer cmd, VkImage source, VkFormat sourceFormat,
                           const ComposeTarget& target) const {
    // An SRGB target and its UNORM twin hold the same bytes: copied as they are, the window
    // shows what capture writes (a blit would decode the sRGB values to linear ones).
    if (bytesOf(sourceFormat) == bytesOf(target.format)) {
        // A plain copy: on lavapipe ~10x cheaper than the blit, which runs a shader.
        VkImageCopy region{};
        region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.extent = {target.extent.width, target.extent.height, 1};
        vkCmdCopyImage(cmd, source, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target.image,
                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        return;
    }
    const VkOffset3D corner{int32_t(target.extent.width), int32_t(target.extent.height), 1};
    VkImageBlit region{};
    region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.srcOffsets[1] = corner;
    region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.dstOffsets[1] = corner;
    vkCmdBlitImage(cmd, source, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target.image,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region, VK_FILTER_NEAREST);
}

void FrameComposer::copyToHost(VkCommandBuffer cmd, const ComposeTarget& target) {
    const VkDeviceSize size = VkDeviceSize(target.extent.width) * target.extent.height * 4;
    // Sizes change only after a swapchain recreation, which waits for the device.
    if (host_.size() != size)
        host_ = gpu::allocateFor(gpu::readbackBufferName(target.extent),
                                 [&] { return gpu::Buffer(device_, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT); });
    extent_ = target.extent;
    gpu::copyToHost(cmd, target.image, target.extent, host_.get());
}

std::vector<uint8_t> FrameComposer::rgba(VkFormat format) const {
    const auto* bytes = reinterpret_cast<const uint8_t*>(host_.data());
    std::vector<uint8_t> out(bytes, bytes + host_.size());
    const bool bgra = format == VK_FORMAT_B8G8R8A8_UNORM || format == VK_FORMAT_B8G8R8A8_SRGB;
    if (bgra)
        for (std::size_t i = 0; i < out.size(); i += 4) std::swap(out[i], out[i + 2]);
    return out;
}

}  // namespace vkphong::viewer
