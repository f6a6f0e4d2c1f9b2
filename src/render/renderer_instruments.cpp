// The Renderer's instruments (docs/instruments.md): the ID and depth pass after the
// scene, and the probe of one pixel. Apart from renderer.cpp so that the colour path
// reads as it did.
#include "render/renderer.h"

#include "shader_interface_table.h"

#include "gpu/memory.h"

#include <bit>
#include <limits>

namespace vkphong::render {
namespace {

constexpr VkPipelineStageFlags2 kColorStage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
constexpr VkPipelineStageFlags2 kDepthStages =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkAccessFlags2 kColorAccess = VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
constexpr VkAccessFlags2 kDepthAccess =
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;

}  // namespace

void Renderer::createInstrumentTargets(const std::string& size) {
    instruments_ = gpu::allocateFor("the instrument image" + size, [&] {
        return gpu::Image(device_, {extent_, kInstrumentFormat,
                                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                        VK_IMAGE_USAGE_SAMPLED_BIT});
    });
    instrumentDepth_ = gpu::allocateFor("the instrument depth image" + size, [&] {
        return gpu::Image(device_, {extent_, depthFormat_, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                                    VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_DEPTH_BIT});
    });
}

// Background: index 0 and the depth +infinity (the PNG writer maps it to 65535).
void Renderer::beginInstrumentRendering(VkCommandBuffer cmd, VkAttachmentLoadOp load, bool depth) const {
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = instruments_.view();
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = load;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.clearValue.color.uint32[0] = 0;
    color.clearValue.color.uint32[1] = std::bit_cast<uint32_t>(std::numeric_limits<float>::infinity());
    VkRenderingAttachmentInfo depthAttachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depthAttachment.imageView = instrumentDepth_.view();
    depthAttachment.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depthAttachment.loadOp = load;
    depthAttachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    depthAttachment.clearValue.depthStencil = {1.0f, 0};
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, extent_};
    info.layerCount = 1;
    info.colorAttachmentCount = 1;
    info.pColorAttachments = &color;
    info.pDepthAttachment = depth ? &depthAttachment : nullptr;
    vkCmdBeginRendering(cmd, &info);
}

// The same parts as the colour pass: the first clears (after earlier copies out of the
// image), a later one loads what the part before it wrote, the last leaves the image
// ready to be copied out.
void Renderer::recordInstrumentPass(VkCommandBuffer cmd, uint32_t slot, const shader::FrameUniforms& frame,
                                    const scene::DrawList& draws, FramePart part, bool first, bool last) {
    gpu::transition(cmd, instruments_.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                    {first ? VK_IMAGE_LAYOUT_UNDEFINED : VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     first ? VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT : kColorStage,
                     first ? VkAccessFlags2{0} : VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, kColorStage, kColorAccess});
    gpu::transition(cmd, instrumentDepth_.get(), VK_IMAGE_ASPECT_DEPTH_BIT,
                    {first ? VK_IMAGE_LAYOUT_UNDEFINED : VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, kDepthStages,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, kDepthStages, kDepthAccess});
    beginInstrumentRendering(cmd, first ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD, true);
    drawAll(cmd, slot, frame, draws, part, DrawPass{InstrumentPipelines::Kind::Ids, std::nullopt});
    vkCmdEndRendering(cmd);
    if (last)
        gpu::transition(cmd, instruments_.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                        {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kColorStage,
                         VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                         VK_ACCESS_2_TRANSFER_READ_BIT});
}

// The probe's draw over the one pixel, into the instrument image (it rewrites only the
// value already there: other fragments are discarded), then the buffer made visible.
void Renderer::recordProbe(VkCommandBuffer cmd, uint32_t slot, const scene::DrawList& draws,
                           const shader::FrameUniforms& frame, const ProbeTarget& target) {
    if (!instrumentPipelines_) throw std::logic_error("Renderer::recordProbe without config.instruments");
    shader::GpuProbe cleared{};
    cleared.target = {target.drawIndex + 1, target.depthBits, 0, 0};
    probe_.write(std::as_bytes(std::span(&cleared, 1)));
    gpu::transition(cmd, instruments_.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                    {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, kColorStage, kColorAccess});
    beginInstrumentRendering(cmd, VK_ATTACHMENT_LOAD_OP_LOAD, false);
    const std::optional<VkRect2D> scissor = scissor_;
    scissor_ = VkRect2D{target.pixel, {1, 1}};
    scheduleFor(draws, frame, true);  // a frame of its own
    drawAll(cmd, slot, frame, draws, {}, DrawPass{InstrumentPipelines::Kind::Probe, target.drawIndex});
    scissor_ = scissor;
    vkCmdEndRendering(cmd);
    gpu::transition(cmd, instruments_.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                    {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kColorStage,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                     VK_ACCESS_2_TRANSFER_READ_BIT});
    gpu::makeVisibleToHost(cmd, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

const shader::GpuProbe& Renderer::probeResult() const {
    return *reinterpret_cast<const shader::GpuProbe*>(probe_.data());
}

}  // namespace vkphong::render
