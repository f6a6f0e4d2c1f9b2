// Textures onto the GPU: each image's level 0 copied from a staging buffer, the rest
// of its mip chain made by halving blits (linear filter) on the device, and every level
// left in SHADER_READ_ONLY_OPTIMAL. One submission for all of them.
#pragma once

#include "gpu/device.h"
#include "gpu/image.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace vkphong::gpu {

struct TextureImage {
    uint32_t width = 0, height = 0;
    std::span<const std::uint8_t> rgba;  // width * height * 4 bytes, top row first
    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;  // or R8G8B8A8_SRGB: sampling decodes it
    bool mipmaps = true;
    std::string name;  // for a message when memory runs out: the file, or "FILE: images[N] URI"
};

// floor(log2(max(width, height))) + 1: the full chain down to 1x1.
uint32_t mipLevelCount(uint32_t width, uint32_t height);

// Throws std::runtime_error if the device cannot sample, filter or blit a format, and an
// OutOfMemoryError (memory.h) naming the texture and its size when memory runs out.
std::vector<Image> uploadTextures(const Device& device, std::span<const TextureImage> textures);

}  // namespace vkphong::gpu
