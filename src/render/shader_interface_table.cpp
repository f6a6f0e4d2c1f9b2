#include "shader_interface_table.h"

#include <algorithm>
#include <span>
#include <stdexcept>

namespace vkphong::render {
namespace {

// No two rows may claim one slot; a new row that does fails the build here.
template <typename Rows, typename Key>
constexpr bool distinct(const Rows& rows, Key key) {
    for (std::size_t i = 0; i < rows.size(); ++i)
        for (std::size_t j = i + 1; j < rows.size(); ++j)
            if (rows[i].*key == rows[j].*key) return false;
    return true;
}
static_assert(distinct(kPushMembers, &PushMemberRow::offset));
// No two rows may claim one (set, binding), in either table.
constexpr bool overlap(const BindingRow& a, const BindingRow& b) {
    return a.set == b.set && a.binding < b.binding + b.bindings && b.binding < a.binding + a.bindings;
}
constexpr bool distinctSlots() {
    std::array<BindingRow, kBindings.size() + kPlaygroundBindings.size() + 1> rows{};
    std::size_t n = 0;
    rows[n++] = kProbeBinding;
    for (const BindingRow& row : kBindings) rows[n++] = row;
    for (const BindingRow& row : kPlaygroundBindings) rows[n++] = row;
    for (std::size_t i = 0; i < rows.size(); ++i)
        for (std::size_t j = i + 1; j < rows.size(); ++j)
            if (overlap(rows[i], rows[j])) return false;
    return true;
}
static_assert(distinctSlots());
static_assert(distinct(kAttributes, &AttributeRow::location));

VkDescriptorType vulkanType(glsl::DescriptorType type) {
    switch (type) {
    case glsl::DescriptorType::UniformBuffer: return VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    case glsl::DescriptorType::StorageBuffer: return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    case glsl::DescriptorType::CombinedImageSampler: return VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    case glsl::DescriptorType::SampledImage: return VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE;
    case glsl::DescriptorType::Sampler: return VK_DESCRIPTOR_TYPE_SAMPLER;
    case glsl::DescriptorType::StorageImage: return VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    case glsl::DescriptorType::UniformTexelBuffer: return VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
    case glsl::DescriptorType::StorageTexelBuffer: return VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER;
    case glsl::DescriptorType::InputAttachment: return VK_DESCRIPTOR_TYPE_INPUT_ATTACHMENT;
    case glsl::DescriptorType::AccelerationStructure: return VK_DESCRIPTOR_TYPE_ACCELERATION_STRUCTURE_KHR;
    case glsl::DescriptorType::Other: break;
    }
    throw std::logic_error("an interface row with no Vulkan descriptor type");
}

glsl::Descriptor descriptorOf(const BindingRow& row, uint32_t index) {
    glsl::Descriptor d{row.set, row.binding + index, row.type, std::string(row.name), 1, row.size, {}};
    if (!row.array.empty()) d.members.push_back({std::string(row.array), row.size});
    return d;
}

// Each row of both tables, once per binding it covers.
template <typename Visit>
void forEachBinding(Visit visit) {
    for (const std::span<const BindingRow> table : {std::span<const BindingRow>(kBindings),
                                                    std::span<const BindingRow>(kPlaygroundBindings)})
        for (const BindingRow& row : table)
            for (uint32_t i = 0; i < row.bindings; ++i) visit(row, i);
}

glsl::ShaderInterface makeHostInterface() {
    glsl::ShaderInterface host;
    host.pushBlock = kPushBlock;
    host.pushSize = kPushSize;
    for (const PushMemberRow& m : kPushMembers)
        host.push.push_back({std::string(m.name), m.offset, std::string(m.type), false, {}});
    forEachBinding([&](const BindingRow& row, uint32_t i) { host.descriptors.push_back(descriptorOf(row, i)); });
    for (const AttributeRow& a : kAttributes)
        host.inputs.push_back({std::string(a.name), a.location, std::string(a.type), 1});
    host.outputs.push_back({std::string(kColorOutput.name), kColorOutput.location, std::string(kColorOutput.type), 1});
    return host;
}

}  // namespace

gpu::Binding descriptorBinding(const BindingRow& row, uint32_t index) {
    return {row.binding + index, vulkanType(row.type), row.stages};
}

std::vector<gpu::Binding> descriptorBindings(uint32_t set) {
    std::vector<gpu::Binding> bindings;
    forEachBinding([&](const BindingRow& row, uint32_t i) {
        if (row.set == set) bindings.push_back(descriptorBinding(row, i));
    });
    if (set == kProbeBinding.set) bindings.push_back(descriptorBinding(kProbeBinding));
    return bindings;
}

gpu::VertexLayout vertexLayout(const std::optional<std::vector<uint32_t>>& locations) {
    gpu::VertexLayout layout{kVertexStride, {}};
    for (const AttributeRow& a : kAttributes) {
        if (!locations || std::find(locations->begin(), locations->end(), a.location) != locations->end()) {
            layout.attributes.push_back({a.location, 0, a.format, a.offset});
        }
    }
    return layout;
}

const glsl::ShaderInterface& hostInterface() {
    static const glsl::ShaderInterface host = makeHostInterface();
    return host;
}

}  // namespace vkphong::render
