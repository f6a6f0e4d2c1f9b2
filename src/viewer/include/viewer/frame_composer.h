// The end of every viewer frame on a swapchain image, as one sequence with explicit
// layouts: the renderer's image copied in (TRANSFER_DST; a plain copy when the formats
// match, else a blit, which swizzles RGBA to BGRA exactly for 8-bit UNORM) unless the
// renderer drew into the swapchain image itself (COLOR_ATTACHMENT), the panel
// drawn over it when shown (COLOR_ATTACHMENT), a copy to a host buffer when a
// screenshot is wanted (TRANSFER_SRC), and the hand-off to presentation (PRESENT_SRC).
#pragma once

#include "viewer/imgui_layer.h"

#include "gpu/buffer.h"
#include "gpu/device.h"

#include <vector>

namespace vkphong::viewer {

struct ComposeTarget {
    VkImage image;
    uint32_t index;  // swapchain image index, for the panel's framebuffer
    VkFormat format;
    VkExtent2D extent;
};

class FrameComposer {
public:
    explicit FrameComposer(const gpu::Device& device) : device_(device) {}

    // `source` (the renderer's image, in TRANSFER_SRC_OPTIMAL) into `target`, whose old
    // contents are discarded; the panel over it if `ui` is given; a copy to the host
    // if `readback`. Leaves `target` in PRESENT_SRC_KHR.
    void record(VkCommandBuffer cmd, VkImage source, VkFormat sourceFormat, const ComposeTarget& target,
                ImguiLayer* ui, bool readback);
    // The same for a frame the renderer drew into `target` itself (Renderer::recordInto),
    // which is in COLOR_ATTACHMENT_OPTIMAL: no copy.
    void recordDrawn(VkCommandBuffer cmd, const ComposeTarget& target, ImguiLayer* ui, bool readback);

    uint32_t width() const { return extent_.width; }
    uint32_t height() const { return extent_.height; }
    // The last frame copied to the host, as RGBA8, top row first (BGRA swapped back).
    // Valid once that frame has finished on the device.
    std::vector<uint8_t> rgba(VkFormat format) const;

private:
    // Once the frame is in `target` (copied in, or drawn as an attachment): the panel,
    // the readback, the hand-off to presentation.
    void finish(VkCommandBuffer cmd, const ComposeTarget& target, bool copiedIn, ImguiLayer* ui, bool readback);
    void copyIn(VkCommandBuffer cmd, VkImage source, VkFormat sourceFormat, const ComposeTarget& target) const;
    void copyToHost(VkCommandBuffer cmd, const ComposeTarget& target);

    const gpu::Device& device_;
    gpu::Buffer host_;
    VkExtent2D extent_{};
};

}  // namespace vkphong::viewer
