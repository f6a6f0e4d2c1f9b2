#include "gpu/descriptors.h"

#include "gpu/check.h"

#include <vector>

namespace vkphong::gpu {

UniqueDescriptorSetLayout makeDescriptorSetLayout(VkDevice device, std::span<const Binding> bindings) {
    std::vector<VkDescriptorSetLayoutBinding> vk;
    for (const Binding& b : bindings) vk.push_back({b.binding, b.type, 1, b.stages, nullptr});
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = static_cast<uint32_t>(vk.size());
    info.pBindings = vk.data();
    VkDescriptorSetLayout layout;
    VK_CHECK(vkCreateDescriptorSetLayout(device, &info, nullptr, &layout));
    return UniqueDescriptorSetLayout(device, layout);
}

UniqueDescriptorPool makeDescriptorPool(VkDevice device, std::span<const Binding> bindings, uint32_t sets) {
    std::vector<VkDescriptorPoolSize> sizes;
    for (const Binding& b : bindings) sizes.push_back({b.type, sets});
    VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    info.maxSets = sets;
    info.poolSizeCount = static_cast<uint32_t>(sizes.size());
    info.pPoolSizes = sizes.data();
    VkDescriptorPool pool;
    VK_CHECK(vkCreateDescriptorPool(device, &info, nullptr, &pool));
    return UniqueDescriptorPool(device, pool);
}

VkDescriptorSet allocateDescriptorSet(VkDevice device, VkDescriptorPool pool, VkDescriptorSetLayout layout) {
    VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    info.descriptorPool = pool;
    info.descriptorSetCount = 1;
    info.pSetLayouts = &layout;
    VkDescriptorSet set;
    VK_CHECK(vkAllocateDescriptorSets(device, &info, &set));
    return set;
}

namespace {

// One descriptor of `binding` in `set`, its buffer or image info set by the caller.
VkWriteDescriptorSet writeOf(VkDescriptorSet set, const Binding& binding) {
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = set;
    write.dstBinding = binding.binding;
    write.descriptorCount = 1;
    write.descriptorType = binding.type;
    return write;
}

}  // namespace

void writeBufferDescriptor(VkDevice device, VkDescriptorSet set, const Binding& binding, VkBuffer buffer) {
    VkDescriptorBufferInfo bufferInfo{buffer, 0, VK_WHOLE_SIZE};
    VkWriteDescriptorSet write = writeOf(set, binding);
    write.pBufferInfo = &bufferInfo;
    vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
}

void writeImageDescriptor(VkDevice device, VkDescriptorSet set, const Binding& binding, VkImageView view,
                          VkSampler sampler) {
    VkDescriptorImageInfo imageInfo{sampler, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet write = writeOf(set, binding);
    write.pImageInfo = &imageInfo;
    vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
}

}  // namespace vkphong::gpu
