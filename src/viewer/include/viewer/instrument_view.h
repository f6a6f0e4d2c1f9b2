// The viewer's instrument views on the GPU (docs/instruments.md): a full-screen pass of
// shaders/instrument_view.frag over the renderer's instrument image, blended over a copy
// of the lit image into an image of its own, which the viewer then presents. Also reads
// one pixel of the instrument image back, for the probe's target.
#pragma once

#include "viewer/instrument_colors.h"
#include "viewer/view_state.h"

#include "gpu/buffer.h"
#include "gpu/device.h"
#include "gpu/handle.h"
#include "gpu/image.h"

#include <glm/vec2.hpp>

#include <cstdint>

namespace vkphong::viewer {



// What the pass draws; as instrument_view.frag's push constants.
struct InstrumentOverlay {
    ViewMode view = ViewMode::Color;
    std::uint32_t outline = 0;  // the outlined draw's index + 1, 0 none
    std::uint32_t highlightFirst = 0, highlightEnd = 0;  // tinted draws: ids (index + 1) in [first, end)
    DepthRange depth;
    // Nothing to draw: the lit image is shown as the renderer left it.
    bool empty() const { return view == ViewMode::Color && outline == 0 && highlightFirst >= highlightEnd; }
};

class InstrumentView {
public:
    // `format`: the lit image's (an SRGB one is written through its UNORM twin: the bytes
    // are copied as they are, and the views' greys are exact 8-bit values).
    InstrumentView(const gpu::Device& device, VkFormat format);

    // After Renderer::record: `color` and `instruments` in TRANSFER_SRC_OPTIMAL, left so;
    // `instrumentView` the renderer's view of it. The result, image(), is in
    // TRANSFER_SRC_OPTIMAL too. The instrument image may change (a resize) only while the
    // device is idle.
    void record(VkCommandBuffer cmd, VkImage color, VkImage instruments, VkImageView instrumentView,
                VkExtent2D extent, const InstrumentOverlay& overlay);
    VkImage image() const { return output_.get(); }
    VkFormat format() const { return format_; }

    // Copies pixel `at` of `instruments` (TRANSFER_SRC_OPTIMAL) to the host: picked()
    // holds it once the submission is done (x: index + 1, y: depth bits).
    void recordPick(VkCommandBuffer cmd, VkImage instruments, glm::uvec2 at);
    glm::uvec2 picked() const;

private:
    void bindInstruments(VkImageView instruments, VkExtent2D extent);
    void draw(VkCommandBuffer cmd, VkExtent2D extent, const InstrumentOverlay& overlay) const;

    const gpu::Device& device_;
    VkFormat format_;
    gpu::UniqueDescriptorSetLayout setLayout_;
    gpu::UniquePipelineLayout layout_;
    gpu::UniqueShaderModule vertex_, fragment_;
    gpu::UniquePipeline pipeline_;
    gpu::UniqueSampler sampler_;
    gpu::UniqueDescriptorPool pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    VkImageView bound_ = VK_NULL_HANDLE;  // the renderer's view of its instrument image, in the set
    gpu::Image output_;
    VkExtent2D extent_{};
    gpu::Buffer pick_;
};

}  // namespace vkphong::viewer
