// The shader playground's set 2 (docs/cli.md, "Shader playground"): the Params block's
// bytes, written per frame slot, and the --texture images at bindings 1 and up. A
// binding no image was given keeps a 1x1 black texture, so the set is always complete
// (the command refuses a shader that samples a binding nothing binds).
#pragma once

#include "gpu/buffer.h"
#include "gpu/device.h"
#include "gpu/image.h"
#include "scene/texture.h"

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace vkphong::render {

// What set 2 starts with: the Params bytes and the images by binding.
struct UserTexture {
    uint32_t binding = 0;
    scene::Texture image;
};
struct UserSetContents {
    std::vector<std::byte> params;
    std::vector<UserTexture> textures;
};

class UserSet {
public:
    // `layout`: set kUserSet's layout, as the pipeline layout holds it.
    UserSet(const gpu::Device& device, VkDescriptorSetLayout layout, uint32_t slots);

    // The Params block's bytes from the next frame on: at most VKPHONG_MAX_PARAMS_BYTES;
    // the rest of the block reads 0.
    void setParams(std::span<const std::byte> bytes);
    // The image sampled at `binding` (BINDING_FIRST_USER_TEXTURE and up), sampled as
    // stored (UNORM) or decoded from sRGB as texture.srgb says. The device must be idle.
    void setTexture(uint32_t binding, const scene::Texture& texture);

    void set(const UserSetContents& contents);  // setParams and setTexture of each

    // Copies the params into `slot`'s buffer; the set to bind for that frame.
    VkDescriptorSet prepare(uint32_t slot);

private:
    void writeTexture(uint32_t index);  // into every slot's set

    struct Slot {
        gpu::Buffer params;
        VkDescriptorSet set = VK_NULL_HANDLE;
    };
    const gpu::Device& device_;
    std::vector<std::byte> params_;
    gpu::UniqueDescriptorPool pool_;
    std::vector<Slot> slots_;
    std::vector<gpu::Image> images_;        // by binding - BINDING_FIRST_USER_TEXTURE
    std::vector<gpu::UniqueSampler> samplers_;
};

}  // namespace vkphong::render
