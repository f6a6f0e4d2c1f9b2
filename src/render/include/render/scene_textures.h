// The scene's textures on the GPU: one image (with its mip chain) and sampler per
// scene::Texture, plus neutral 1x1 texels (white; the flat normal) for the maps a
// material lacks, and a descriptor set (set kTextureSet, one binding per map) for each
// material, which its draws bind.
#pragma once

#include "gpu/descriptors.h"
#include "gpu/device.h"
#include "gpu/image.h"
#include "gpu/texture_upload.h"
#include "scene/scene.h"

#include <optional>
#include <span>
#include <vector>

namespace vkphong::render {

class SceneTextures {
public:
    // `layout`: set kTextureSet's layout, as the pipeline layout holds it. `encoding`:
    // srgb samples colour textures (Texture::srgb) decoded, linear every texture as stored.
    SceneTextures(const gpu::Device& device, const scene::Scene& scene, VkDescriptorSetLayout layout,
                  scene::ColorEncoding encoding);

    // The set to bind for a material's draws (an index into Scene::materials); none:
    // every binding neutral.
    VkDescriptorSet set(std::optional<uint32_t> material) const { return sets_.at(material ? *material + 1 : 0); }

private:
    void writeSet(const gpu::Device& device, VkDescriptorSetLayout layout, std::span<const gpu::Binding> bindings,
                  const scene::Material& material);

    std::vector<gpu::Image> images_;  // [0]: white, [1]: the flat normal; then Scene::textures in order
    std::vector<gpu::UniqueSampler> samplers_;
    gpu::UniqueDescriptorPool pool_;
    std::vector<VkDescriptorSet> sets_;
};

// A texture as the upload takes it: RGBA8, sampled as sRGB or UNORM as texture.srgb says,
// or UNORM (as stored) whatever it says when `decode` is false.
gpu::TextureImage uploadOf(const scene::Texture& texture, bool decode = true);

// scene::Sampler as Vulkan's sampler state (linear, nearest, repeat, clamp, mirror;
// the mip chain used only when the texture has one).
VkSamplerCreateInfo samplerInfo(const scene::Sampler& sampler, uint32_t mipLevels);

}  // namespace vkphong::render
