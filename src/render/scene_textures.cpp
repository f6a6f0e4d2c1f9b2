#include "render/scene_textures.h"

#include "shader_interface_table.h"

#include "render/material_maps.h"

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
// A tangent-space normal of (0, 0, 1), as near as 8 bits get: what an absent normal map gives.
constexpr std::array<std::uint8_t, 4> kFlatNormal{128, 128, 255, 255};
constexpr uint32_t kNeutralImages = 2;  // images_[0] white, [1] the flat normal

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
    std::vector<gpu::TextureImage> uploads{{1, 1, kWhite, VK_FORMAT_R8G8B8A8_UNORM, false, "white"},
                                           {1, 1, kFlatNormal, VK_FORMAT_R8G8B8A8_UNORM, false, "flat normal"}};
    const bool decode = encoding == scene::ColorEncoding::Srgb;
    for (const scene::Texture& t : scene.textures) uploads.push_back(uploadOf(t, decode));
    images_ = gpu::uploadTextures(device, uploads);
    for (uint32_t i = 0; i < uploads.size(); ++i) {
        const scene::Sampler sampler = i < kNeutralImages ? scene::Sampler{} : scene.textures[i - kNeutralImages].sampler;
        const uint32_t levels = uploads[i].mipmaps ? gpu::mipLevelCount(uploads[i].width, uploads[i].height) : 1;
        samplers_.push_back(gpu::makeSampler(device.get(), samplerInfo(sampler, levels)));
    }

    std::vector<gpu::Binding> bindings;
    for (const BindingRow& row : kMapBindings) bindings.push_back(descriptorBinding(row));
    const auto sets = static_cast<uint32_t>(scene.materials.size() + 1);
    pool_ = gpu::makeDescriptorPool(device.get(), bindings, sets);
    writeSet(device, layout, bindings, scene::Material{});  // sets_[0]: no maps
    for (const scene::Material& m : scene.materials) writeSet(device, layout, bindings, m);
}

// A set of every map binding: the material's image where it has the map, else a neutral one.
void SceneTextures::writeSet(const gpu::Device& device, VkDescriptorSetLayout layout,
                             std::span<const gpu::Binding> bindings, const scene::Material& material) {
    sets_.push_back(gpu::allocateDescriptorSet(device.get(), pool_.get(), layout));
    const auto maps = mapsOf(material);
    for (std::size_t b = 0; b < maps.size(); ++b) {
        const uint32_t neutral = kMapBindings[b].binding == BINDING_NORMAL_TEXTURE ? 1 : 0;
        const uint32_t image = maps[b] ? maps[b]->texture + kNeutralImages : neutral;
        gpu::writeImageDescriptor(device.get(), sets_.back(), bindings[b], images_.at(image).view(),
                                  samplers_.at(image).get());
    }
}

}  // namespace vkphong::render
