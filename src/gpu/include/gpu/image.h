// A 2D image in device memory with one view of all its mip levels: render targets,
// their resolves, and textures.
#pragma once

#include "gpu/device.h"
#include "gpu/handle.h"

namespace vkphong::gpu {

struct ImageDesc {
    VkExtent2D extent{};
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkImageUsageFlags usage = 0;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    uint32_t mipLevels = 1;
};

class Image {
public:
    Image() = default;
    Image(const Device& device, const ImageDesc& desc);
    Image(Image&&) noexcept = default;
    Image& operator=(Image&&) noexcept = default;

    VkImage get() const { return image_.get(); }
    VkImageView view() const { return view_.get(); }

private:
    // Declared in dependency order: destroyed view, image, then memory.
    UniqueMemory memory_;
    UniqueImage image_;
    UniqueImageView view_;
};

// An image layout transition (synchronization2) of `levels` mip levels from `baseLevel`.
struct Transition {
    VkImageLayout from, to;
    VkPipelineStageFlags2 srcStage;
    VkAccessFlags2 srcAccess;
    VkPipelineStageFlags2 dstStage;
    VkAccessFlags2 dstAccess;
    uint32_t baseLevel = 0, levels = 1;
};
void transition(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, const Transition& t);

// A sampler of `info`'s state, for the images above.
UniqueSampler makeSampler(VkDevice device, const VkSamplerCreateInfo& info);

// Copies a whole colour image (in TRANSFER_SRC_OPTIMAL) into `buffer`, its texels
// tightly packed (4 bytes each for RGBA8, 8 for the instruments' R32G32_UINT), and makes the bytes visible to the host once the submission is done.
void copyToHost(VkCommandBuffer cmd, VkImage image, VkExtent2D extent, VkBuffer buffer);

// Makes what `stage` wrote with `access` (a copy, a shader's storage writes) visible to
// the host once the submission is done.
void makeVisibleToHost(VkCommandBuffer cmd, VkPipelineStageFlags2 stage, VkAccessFlags2 access);

}  // namespace vkphong::gpu
