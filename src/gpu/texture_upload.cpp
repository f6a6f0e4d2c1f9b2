#include "gpu/texture_upload.h"

#include "gpu/buffer.h"
#include "gpu/commands.h"
#include "gpu/memory.h"

#include <algorithm>
#include <bit>
#include <stdexcept>
#include <string>

namespace vkphong::gpu {
namespace {

void requireFeatures(const Device& device, VkFormat format, bool mipmaps) {
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(device.physical(), format, &props);
    VkFormatFeatureFlags need = VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
    if (mipmaps) need |= VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT;
    if ((props.optimalTilingFeatures & need) != need) {
        throw std::runtime_error(std::string(device.properties().deviceName) + " cannot sample, filter and blit format " +
                                 std::to_string(format) + ", which textures need");
    }
}

// Level `level - 1` (in TRANSFER_SRC) halved into `level` (in TRANSFER_DST).
void blitLevel(VkCommandBuffer cmd, VkImage image, uint32_t level, VkExtent2D from) {
    const auto half = [](uint32_t n) { return std::max(1u, n / 2); };
    VkImageBlit region{};
    region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 0, 1};
    region.srcOffsets[1] = {int32_t(from.width), int32_t(from.height), 1};
    region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
    region.dstOffsets[1] = {int32_t(half(from.width)), int32_t(half(from.height)), 1};
    vkCmdBlitImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                   &region, VK_FILTER_LINEAR);
}

// Records the copy of level 0 and the blits down the chain; every level ends readable
// by fragment shaders.
void recordUpload(VkCommandBuffer cmd, VkImage image, const TextureImage& t, uint32_t levels, VkBuffer staging) {
    constexpr auto copy = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    constexpr auto fragment = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
    transition(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
               {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0, copy,
                VK_ACCESS_2_TRANSFER_WRITE_BIT, 0, levels});
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {t.width, t.height, 1};
    vkCmdCopyBufferToImage(cmd, staging, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    VkExtent2D extent{t.width, t.height};
    for (uint32_t level = 1; level < levels; ++level) {
        transition(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                   {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, copy,
                    VK_ACCESS_2_TRANSFER_WRITE_BIT, copy, VK_ACCESS_2_TRANSFER_READ_BIT, level - 1, 1});
        blitLevel(cmd, image, level, extent);
        extent = {std::max(1u, extent.width / 2), std::max(1u, extent.height / 2)};
    }
    // Levels above the last are in TRANSFER_SRC now; the last is still TRANSFER_DST.
    if (levels > 1) {
        transition(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                   {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, copy,
                    VK_ACCESS_2_TRANSFER_READ_BIT, fragment, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, 0, levels - 1});
    }
    transition(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
               {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, copy,
                VK_ACCESS_2_TRANSFER_WRITE_BIT, fragment, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, levels - 1, 1});
}

}  // namespace

uint32_t mipLevelCount(uint32_t width, uint32_t height) {
    return static_cast<uint32_t>(std::bit_width(std::max({width, height, 1u})));
}

std::vector<Image> uploadTextures(const Device& device, std::span<const TextureImage> textures) {
    std::vector<Image> images;
    if (textures.empty()) return images;
    std::vector<Buffer> staging;
    UniqueCommandPool pool = makeCommandPool(device);
    VkCommandBuffer cmd = allocateCommandBuffer(device.get(), pool.get());
    beginCommands(cmd);
    for (const TextureImage& t : textures) {
        requireFeatures(device, t.format, t.mipmaps);
        const uint32_t levels = t.mipmaps ? mipLevelCount(t.width, t.height) : 1;
        constexpr VkImageUsageFlags usage =
            VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        const std::string what =
            "texture '" + t.name + "' (" + std::to_string(t.width) + " x " + std::to_string(t.height) + ")";
        images.push_back(allocateFor(what, [&] {
            return Image(device, ImageDesc{{t.width, t.height}, t.format, usage, VK_SAMPLE_COUNT_1_BIT,
                                           VK_IMAGE_ASPECT_COLOR_BIT, levels});
        }));
        staging.push_back(allocateFor(what + ", its staging buffer", [&] {
            return makeBuffer(device, std::as_bytes(t.rgba), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
        }));
        recordUpload(cmd, images.back().get(), t, levels, staging.back().get());
    }
    endCommands(cmd);
    submitAndWait(device, cmd);
    return images;
}

}  // namespace vkphong::gpu
