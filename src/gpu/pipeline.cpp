#include "gpu/pipeline.h"

#include "gpu/check.h"

#include <array>

namespace vkphong::gpu {

namespace {

constexpr std::array kDynamicStates{VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR, VK_DYNAMIC_STATE_CULL_MODE,
                                    VK_DYNAMIC_STATE_FRONT_FACE};

// Specialization constants 0, 1, 2, ...: 32 bits each, packed in order.
std::vector<VkSpecializationMapEntry> specializationEntries(std::size_t count) {
    std::vector<VkSpecializationMapEntry> entries;
    for (uint32_t id = 0; id < count; ++id) entries.push_back({id, id * uint32_t(sizeof(uint32_t)), sizeof(uint32_t)});
    return entries;
}

std::array<VkPipelineShaderStageCreateInfo, 2> shaderStages(const PipelineDesc& desc,
                                                            const VkSpecializationInfo* specialization) {
    std::array<VkPipelineShaderStageCreateInfo, 2> stages{};
    stages[0] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0,
                 VK_SHADER_STAGE_VERTEX_BIT, desc.vertex, "main", specialization};
    stages[1] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0,
                 VK_SHADER_STAGE_FRAGMENT_BIT, desc.fragment, "main", specialization};
    return stages;
}

VkPipelineVertexInputStateCreateInfo vertexInputState(const VertexLayout& layout,
                                                      const VkVertexInputBindingDescription* binding) {
    VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    // No attributes (a full-screen triangle made from gl_VertexIndex): no vertex buffer.
    vertexInput.vertexBindingDescriptionCount = layout.attributes.empty() ? 0 : 1;
    vertexInput.pVertexBindingDescriptions = binding;
    vertexInput.vertexAttributeDescriptionCount = static_cast<uint32_t>(layout.attributes.size());
    vertexInput.pVertexAttributeDescriptions = layout.attributes.data();
    return vertexInput;
}

VkPipelineInputAssemblyStateCreateInfo listOf(VkPrimitiveTopology topology) {
    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = topology;
    return assembly;
}

// One viewport and scissor, both set at draw time.
VkPipelineViewportStateCreateInfo oneViewport() {
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    return viewport;
}

// Filled polygons; cull mode and front face are dynamic.
VkPipelineRasterizationStateCreateInfo filledPolygons() {
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.lineWidth = 1.0f;
    return raster;
}

VkPipelineMultisampleStateCreateInfo multisampleState(VkSampleCountFlagBits samples) {
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = samples;
    return multisample;
}

// The nearest surface wins and is written (blended surfaces are tested only).
VkPipelineDepthStencilStateCreateInfo depthLess(bool write) {
    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = VK_TRUE;
    depth.depthWriteEnable = write ? VK_TRUE : VK_FALSE;
    depth.depthCompareOp = VK_COMPARE_OP_LESS;
    return depth;
}

// No blending: the fragment's colour replaces all four channels. Blending: rgb becomes
// a src + (1 - a) dst, and alpha stays the image's (0 src + 1 dst).
VkPipelineColorBlendAttachmentState writeAllChannels(bool blend) {
    VkPipelineColorBlendAttachmentState blendAttachment{};
    blendAttachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                     VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    if (!blend) return blendAttachment;
    blendAttachment.blendEnable = VK_TRUE;
    blendAttachment.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
    blendAttachment.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    blendAttachment.colorBlendOp = VK_BLEND_OP_ADD;
    blendAttachment.srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO;
    blendAttachment.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    blendAttachment.alphaBlendOp = VK_BLEND_OP_ADD;
    return blendAttachment;
}

VkPipelineColorBlendStateCreateInfo colorBlendState(const VkPipelineColorBlendAttachmentState* attachment) {
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = 1;
    blend.pAttachments = attachment;
    return blend;
}

VkPipelineDynamicStateCreateInfo dynamicState() {
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = static_cast<uint32_t>(kDynamicStates.size());
    dynamic.pDynamicStates = kDynamicStates.data();
    return dynamic;
}

// Dynamic rendering: one colour attachment and a depth attachment, no render pass.
VkPipelineRenderingCreateInfo renderingFormats(const PipelineDesc& desc) {
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachmentFormats = &desc.colorFormat;
    rendering.depthAttachmentFormat = desc.depthFormat;
    return rendering;
}

}  // namespace

UniquePipeline makeGraphicsPipeline(VkDevice device, const PipelineDesc& desc) {
    const std::vector<VkSpecializationMapEntry> entries = specializationEntries(desc.specialization.size());
    const VkSpecializationInfo specialization{static_cast<uint32_t>(entries.size()), entries.data(),
                                              desc.specialization.size() * sizeof(uint32_t),
                                              desc.specialization.data()};
    const std::array<VkPipelineShaderStageCreateInfo, 2> stages = shaderStages(desc, &specialization);
    const VkVertexInputBindingDescription binding{0, desc.vertexLayout.stride, VK_VERTEX_INPUT_RATE_VERTEX};
    const VkPipelineVertexInputStateCreateInfo vertexInput = vertexInputState(desc.vertexLayout, &binding);
    const VkPipelineInputAssemblyStateCreateInfo assembly = listOf(desc.topology);
    const VkPipelineViewportStateCreateInfo viewport = oneViewport();
    const VkPipelineRasterizationStateCreateInfo raster = filledPolygons();
    const VkPipelineMultisampleStateCreateInfo multisample = multisampleState(desc.samples);
    const VkPipelineDepthStencilStateCreateInfo depth = depthLess(!desc.blend);
    const VkPipelineColorBlendAttachmentState blendAttachment = writeAllChannels(desc.blend);
    const VkPipelineColorBlendStateCreateInfo blend = colorBlendState(&blendAttachment);
    const VkPipelineDynamicStateCreateInfo dynamic = dynamicState();
    const VkPipelineRenderingCreateInfo rendering = renderingFormats(desc);

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.pNext = &rendering;
    info.stageCount = static_cast<uint32_t>(stages.size());
    info.pStages = stages.data();
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = desc.depthFormat == VK_FORMAT_UNDEFINED ? nullptr : &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = desc.layout;
    VkPipeline pipeline;
    VK_CHECK(vkCreateGraphicsPipelines(device, desc.cache, 1, &info, nullptr, &pipeline));
    return UniquePipeline(device, pipeline);
}

UniquePipelineLayout makePipelineLayout(VkDevice device, std::span<const VkDescriptorSetLayout> sets,
                                        std::span<const VkPushConstantRange> pushRanges) {
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = static_cast<uint32_t>(sets.size());
    info.pSetLayouts = sets.data();
    info.pushConstantRangeCount = static_cast<uint32_t>(pushRanges.size());
    info.pPushConstantRanges = pushRanges.data();
    VkPipelineLayout layout;
    VK_CHECK(vkCreatePipelineLayout(device, &info, nullptr, &layout));
    return UniquePipelineLayout(device, layout);
}

}  // namespace vkphong::gpu
