#include "viewer/instrument_view.h"

#include "instrument_view.frag.h"
#include "screen.vert.h"

#include "gpu/descriptors.h"
#include "gpu/memory.h"
#include "gpu/pipeline.h"
#include "gpu/shader.h"

#include <array>

namespace vkphong::viewer {
namespace {

constexpr gpu::Binding kInstrumentBinding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT};

// instrument_view.frag's push constants.
struct ViewPush {
    std::uint32_t mode, outline, highlightFirst, highlightEnd;
    float depthNear, depthFar;
};

VkFormat unormOf(VkFormat format) {
    if (format == VK_FORMAT_B8G8R8A8_SRGB) return VK_FORMAT_B8G8R8A8_UNORM;
    if (format == VK_FORMAT_R8G8B8A8_SRGB) return VK_FORMAT_R8G8B8A8_UNORM;
    return format;
}

constexpr VkPipelineStageFlags2 kTransfer = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
constexpr VkPipelineStageFlags2 kFragment = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
constexpr VkPipelineStageFlags2 kAttachment = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;

void move(VkCommandBuffer cmd, VkImage image, const gpu::Transition& t) {
    gpu::transition(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, t);
}

}  // namespace

InstrumentView::InstrumentView(const gpu::Device& device, VkFormat format)
    : device_(device), format_(unormOf(format)) {
    const VkDevice vk = device.get();
    setLayout_ = gpu::makeDescriptorSetLayout(vk, std::span(&kInstrumentBinding, 1));
    const VkPushConstantRange push{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(ViewPush)};
    const VkDescriptorSetLayout sets[] = {setLayout_.get()};
    layout_ = gpu::makePipelineLayout(vk, sets, std::span(&push, 1));
    vertex_ = gpu::makeShaderModule(vk, screen_vert_spv);
    fragment_ = gpu::makeShaderModule(vk, instrument_view_frag_spv);
    gpu::PipelineDesc desc;
    desc.vertex = vertex_.get();
    desc.fragment = fragment_.get();
    desc.layout = layout_.get();
    desc.colorFormat = format_;
    desc.blend = true;  // alpha 0 keeps the lit image, 1 replaces it
    pipeline_ = gpu::makeGraphicsPipeline(vk, desc);
    VkSamplerCreateInfo sampler{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sampler.magFilter = sampler.minFilter = VK_FILTER_NEAREST;  // read with texelFetch: integers, never filtered
    sampler.addressModeU = sampler.addressModeV = sampler.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler_ = gpu::makeSampler(vk, sampler);
    pool_ = gpu::makeDescriptorPool(vk, std::span(&kInstrumentBinding, 1), 1);
    set_ = gpu::allocateDescriptorSet(vk, pool_.get(), setLayout_.get());
    pick_ = gpu::Buffer(device, sizeof(glm::uvec2), VK_BUFFER_USAGE_TRANSFER_DST_BIT);
}

// The renderer owns the instrument image and its view: bound again when a resize gave
// it new ones; the output image sized with it.
void InstrumentView::bindInstruments(VkImageView instruments, VkExtent2D extent) {
    if (instruments == bound_ && extent.width == extent_.width && extent.height == extent_.height) return;
    gpu::writeImageDescriptor(device_.get(), set_, kInstrumentBinding, instruments, sampler_.get());
    bound_ = instruments;
    extent_ = extent;
    output_ = gpu::allocateFor("the instrument view image", [&] {
        return gpu::Image(device_, {extent, format_,
                                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                        VK_IMAGE_USAGE_TRANSFER_DST_BIT});
    });
}

void InstrumentView::record(VkCommandBuffer cmd, VkImage color, VkImage instruments, VkImageView instrumentView,
                            VkExtent2D extent, const InstrumentOverlay& overlay) {
    bindInstruments(instrumentView, extent);
    // The lit image first (UNDEFINED: last frame's contents, read by its copy out, are dropped).
    move(cmd, output_.get(), {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kTransfer, 0, kTransfer,
                              VK_ACCESS_2_TRANSFER_WRITE_BIT});
    VkImageCopy region{};
    region.srcSubresource = region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.extent = {extent.width, extent.height, 1};
    vkCmdCopyImage(cmd, color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, output_.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   1, &region);
    move(cmd, output_.get(), {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kTransfer,
                              VK_ACCESS_2_TRANSFER_WRITE_BIT, kAttachment,
                              VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
    move(cmd, instruments, {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kTransfer, 0,
                            kFragment, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    draw(cmd, extent, overlay);
    // Back as the renderer left it: the probe and the next frame start from there.
    move(cmd, instruments, {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kFragment, 0,
                            kTransfer | kAttachment, VK_ACCESS_2_TRANSFER_READ_BIT});
    move(cmd, output_.get(), {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kAttachment,
                              VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, kTransfer, VK_ACCESS_2_TRANSFER_READ_BIT});
}

void InstrumentView::draw(VkCommandBuffer cmd, VkExtent2D extent, const InstrumentOverlay& overlay) const {
    VkRenderingAttachmentInfo attachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    attachment.imageView = output_.view();
    attachment.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, extent};
    info.layerCount = 1;
    info.colorAttachmentCount = 1;
    info.pColorAttachments = &attachment;
    vkCmdBeginRendering(cmd, &info);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &set_, 0, nullptr);
    const ViewPush push{std::uint32_t(overlay.view), overlay.outline,     overlay.highlightFirst,
                        overlay.highlightEnd,        overlay.depth.near, overlay.depth.far};
    vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof push, &push);
    const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    const VkRect2D scissor{{0, 0}, extent};
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdSetCullMode(cmd, VK_CULL_MODE_NONE);
    vkCmdSetFrontFace(cmd, VK_FRONT_FACE_COUNTER_CLOCKWISE);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRendering(cmd);
}

void InstrumentView::recordPick(VkCommandBuffer cmd, VkImage instruments, glm::uvec2 at) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageOffset = {int32_t(at.x), int32_t(at.y), 0};
    region.imageExtent = {1, 1, 1};
    vkCmdCopyImageToBuffer(cmd, instruments, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, pick_.get(), 1, &region);
    gpu::makeVisibleToHost(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
}

glm::uvec2 InstrumentView::picked() const { return *reinterpret_cast<const glm::uvec2*>(pick_.data()); }

}  // namespace vkphong::viewer
