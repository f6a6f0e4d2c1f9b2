#include "render/user_set.h"

#include "render/scene_textures.h"
#include "shader_interface_table.h"

#include "gpu/descriptors.h"
#include "gpu/texture_upload.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace vkphong::render {
namespace {

constexpr std::array<std::uint8_t, 4> kBlack{0, 0, 0, 255};

uint32_t textureIndex(uint32_t binding) {
    const uint32_t index = binding - BINDING_FIRST_USER_TEXTURE;
    if (binding < BINDING_FIRST_USER_TEXTURE || index >= VKPHONG_MAX_USER_TEXTURES)
        throw std::out_of_range("user texture binding " + std::to_string(binding));
    return index;
}

}  // namespace

UserSet::UserSet(const gpu::Device& device, VkDescriptorSetLayout layout, uint32_t slots)
    : device_(device), params_(VKPHONG_MAX_PARAMS_BYTES, std::byte{0}) {
    const std::vector<gpu::Binding> bindings = descriptorBindings(kUserSet);
    pool_ = gpu::makeDescriptorPool(device.get(), bindings, slots);
    for (uint32_t i = 0; i < slots; ++i) {
        Slot slot{gpu::Buffer(device, VKPHONG_MAX_PARAMS_BYTES, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT),
                  gpu::allocateDescriptorSet(device.get(), pool_.get(), layout)};
        gpu::writeBufferDescriptor(device.get(), slot.set, descriptorBinding(kParamsBinding), slot.params.get());
        slots_.push_back(std::move(slot));
    }
    const std::vector<gpu::TextureImage> black(VKPHONG_MAX_USER_TEXTURES,
                                               {1, 1, kBlack, VK_FORMAT_R8G8B8A8_UNORM, false, "black"});
    images_ = gpu::uploadTextures(device, black);
    for (uint32_t i = 0; i < VKPHONG_MAX_USER_TEXTURES; ++i) {
        samplers_.push_back(gpu::makeSampler(device.get(), samplerInfo(scene::Sampler{}, 1)));
        writeTexture(i);
    }
}

void UserSet::setParams(std::span<const std::byte> bytes) {
    if (bytes.size() > params_.size())
        throw std::invalid_argument("Params data of " + std::to_string(bytes.size()) + " bytes");
    std::fill(std::copy(bytes.begin(), bytes.end(), params_.begin()), params_.end(), std::byte{0});
}

void UserSet::setTexture(uint32_t binding, const scene::Texture& texture) {
    const uint32_t index = textureIndex(binding);
    const gpu::TextureImage upload = uploadOf(texture);
    std::vector<gpu::Image> uploaded = gpu::uploadTextures(device_, {&upload, 1});
    const uint32_t levels = upload.mipmaps ? gpu::mipLevelCount(upload.width, upload.height) : 1;
    samplers_[index] = gpu::makeSampler(device_.get(), samplerInfo(texture.sampler, levels));
    images_[index] = std::move(uploaded.front());
    writeTexture(index);
}

void UserSet::writeTexture(uint32_t index) {
    const gpu::Binding binding = descriptorBinding(kUserTexturesBinding, index);
    for (const Slot& slot : slots_)
        gpu::writeImageDescriptor(device_.get(), slot.set, binding, images_[index].view(), samplers_[index].get());
}

void UserSet::set(const UserSetContents& contents) {
    setParams(contents.params);
    for (const UserTexture& t : contents.textures) setTexture(t.binding, t.image);
}

VkDescriptorSet UserSet::prepare(uint32_t slot) {
    Slot& s = slots_.at(slot);
    s.params.write(params_);
    return s.set;
}

}  // namespace vkphong::render
