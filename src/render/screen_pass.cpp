#include "render/screen_pass.h"

#include "screen.vert.h"

#include "gpu/pipeline.h"
#include "gpu/shader.h"

#include <utility>

namespace vkphong::render {

ScreenPass::ScreenPass(VkDevice device, VkPipelineLayout layout, VkFormat color, const std::vector<uint32_t>& fragment,
                       VkPipelineCache cache)
    : device_(device),
      layout_(layout),
      color_(color),
      cache_(cache),
      vertex_(gpu::makeShaderModule(device, screen_vert_spv)),
      program_(build(fragment)) {}

ScreenPass::Program ScreenPass::build(const std::vector<uint32_t>& fragment) const {
    Program program;
    program.fragment = gpu::makeShaderModule(device_, fragment);
    gpu::PipelineDesc desc;
    desc.vertex = vertex_.get();
    desc.fragment = program.fragment.get();
    desc.layout = layout_;
    desc.colorFormat = color_;  // no depth attachment: every pixel is written once
    desc.cache = cache_;
    program.pipeline = gpu::makeGraphicsPipeline(device_, desc);
    return program;
}

void ScreenPass::setShader(const std::vector<uint32_t>& fragment) {
    Program next = build(fragment);
    std::swap(program_, next);
}

void ScreenPass::record(VkCommandBuffer cmd, VkExtent2D extent, const VkRect2D& scissor) const {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, program_.pipeline.get());
    const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdSetCullMode(cmd, VK_CULL_MODE_NONE);
    vkCmdSetFrontFace(cmd, VK_FRONT_FACE_COUNTER_CLOCKWISE);
    vkCmdDraw(cmd, 3, 1, 0, 0);
}

}  // namespace vkphong::render
