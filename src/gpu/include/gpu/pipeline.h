// The one graphics pipeline factory: variants (shaders, formats, samples) are
// arguments. Viewport, scissor, cull mode and front face are dynamic, so one
// pipeline draws both mirrored and unmirrored geometry at any target size.
#pragma once

#include "gpu/handle.h"

#include <cstdint>
#include <span>
#include <vector>

namespace vkphong::gpu {

struct VertexLayout {
    uint32_t stride = 0;
    std::vector<VkVertexInputAttributeDescription> attributes;  // binding 0
};

struct PipelineDesc {
    VkShaderModule vertex = VK_NULL_HANDLE;
    VkShaderModule fragment = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VertexLayout vertexLayout;
    VkFormat colorFormat = VK_FORMAT_UNDEFINED;
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;  // UNDEFINED: no depth attachment, no depth test
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;  // or LINE_LIST, POINT_LIST
    // Values of specialization constants 0, 1, 2, ... (32-bit each), for both stages.
    std::vector<uint32_t> specialization;
    // Blended over what is drawn: colour mixed by the fragment's alpha (src-alpha,
    // one-minus-src-alpha), the image's alpha kept, depth tested but not written.
    bool blend = false;
    // The driver's cache to look the pipeline up in and add it to (pipeline_cache.h); none: no cache.
    VkPipelineCache cache = VK_NULL_HANDLE;
};

UniquePipeline makeGraphicsPipeline(VkDevice device, const PipelineDesc& desc);

UniquePipelineLayout makePipelineLayout(VkDevice device, std::span<const VkDescriptorSetLayout> sets,
                                        std::span<const VkPushConstantRange> pushRanges);

}  // namespace vkphong::gpu
