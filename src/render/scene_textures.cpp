#include "render/scene_textures.h"

#include "shader_interface_table.h"

#include "gpu/texture_upload.h"

#include <array>

namespace vkphong::render {
namespace {

VkSamplerAddressMode addressMode(scene::Wrap wrap) {
    switch (wrap) {
    case scene::Wrap::ClampToEdge: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case scene::Wrap::MirroredRepeat: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    case scene::Wrap::Repeat: break;
    }
    return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

VkFilter filter(scene::Filter f) { return f == scene::Filter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR; }

constexpr std::array<std::uint8_t, 4> kWhite{255, 255, 255, 255};

}  // namespace

gpu::TextureImage uploadOf(const scene::Texture& t, bool decode) {
    return {t.width, t.height, t.rgba, t.srgb && decode ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM, t.sampler.mipmaps,
            t.name};
}

VkSamplerCreateInfo samplerInfo(const scene::Sampler& s, uint32_t mipLevels) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = filter(s.mag);
    info.minFilter = filter(s.min);
    info.mipmapMode = s.betweenLevels == scene::Filter::Nearest ? VK_SAMPLER_MIPMAP_MODE_NEAREST
                                                                 : VK_SAMPLER_MIPMAP_MODE_LINEAR;
    info.addressModeU = addressMode(s.wrapU);
    info.addressModeV = addressMode(s.wrapV);
    info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    info.minLod = 0.0f;
    info.maxLod = s.mipmaps ? float(mipLevels - 1) : 0.0f;  // 0: level 0 only, as GL's non-mipmap filters
    return info;
}

SceneTextures::SceneTextures(const gpu::Device& device, const scene::Scene& scene, VkDescriptorSetLayout layout,
                             scene::ColorEncoding encoding) {
    std::vector<gpu::TextureImage> uploads{{1, 1, kWhite, VK_FORMAT_R8G8B8A8_UNORM, false, "white"}};
    const bool decode = encoding == scene::ColorEncoding::Srgb;
    for (const scene::Texture& t : scene.textures) uploads.push_back(uploadOf(t, decode));
    images_ = gpu::uploadTextures(device, uploads);

    const gpu::Binding binding = descriptorBinding(kTextureBinding);
    const auto count = static_cast<uint32_t>(uploads.size());
    pool_ = gpu::makeDescriptorPool(device.get(), {&binding, 1}, count);
    for (uint32_t i = 0; i < count; ++i) {
        const scene::Sampler sampler = i == 0 ? scene::Sampler{} : scene.textures[i - 1].sampler;
        const uint32_t levels = uploads[i].mipmaps ? gpu::mipLevelCount(uploads[i].width, uploads[i].height) : 1;
        samplers_.push_back(gpu::makeSampler(device.get(), samplerInfo(sampler, levels)));
        sets_.push_back(gpu::allocateDescriptorSet(device.get(), pool_.get(), layout));
        gpu::writeImageDescriptor(device.get(), sets_.back(), binding, images_[i].view(), samplers_.back().get());
    }
}

}  // namespace vkphong::render
