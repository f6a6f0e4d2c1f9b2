// Descriptor set layouts, a pool sized for them, and writes of whole buffers.
#pragma once

#include "gpu/handle.h"

#include <span>

namespace vkphong::gpu {

struct Binding {
    uint32_t binding;
    VkDescriptorType type;
    VkShaderStageFlags stages;
};

UniqueDescriptorSetLayout makeDescriptorSetLayout(VkDevice device, std::span<const Binding> bindings);

// A pool with room for `sets` sets of `bindings` each.
UniqueDescriptorPool makeDescriptorPool(VkDevice device, std::span<const Binding> bindings, uint32_t sets);

VkDescriptorSet allocateDescriptorSet(VkDevice device, VkDescriptorPool pool, VkDescriptorSetLayout layout);

// A combined image sampler, the image in SHADER_READ_ONLY_OPTIMAL.
void writeImageDescriptor(VkDevice device, VkDescriptorSet set, const Binding& binding, VkImageView view,
                          VkSampler sampler);

void writeBufferDescriptor(VkDevice device, VkDescriptorSet set, const Binding& binding, VkBuffer buffer);

}  // namespace vkphong::gpu
