// Dear ImGui on the swapchain: its GLFW and Vulkan backends (compiled from the sources
// Debian ships), a render pass that draws the panel over the copied frame, and one
// framebuffer per swapchain image.
#pragma once

#include "gpu/device.h"
#include "gpu/handle.h"
#include "platform/swapchain.h"
#include "platform/window.h"

#include <vector>

namespace vkphong::viewer {

using UniqueRenderPass = gpu::DeviceHandle<VkRenderPass, vkDestroyRenderPass>;
using UniqueFramebuffer = gpu::DeviceHandle<VkFramebuffer, vkDestroyFramebuffer>;

class ImguiLayer {
public:
    ImguiLayer(VkInstance instance, const gpu::Device& device, const platform::Window& window,
               const platform::Swapchain& swapchain);
    ~ImguiLayer();
    ImguiLayer(const ImguiLayer&) = delete;
    ImguiLayer& operator=(const ImguiLayer&) = delete;

    void onSwapchainRecreated(const platform::Swapchain& swapchain);
    void newFrame();     // then build widgets with ImGui::...
    void cancelFrame();  // a frame begun that will not be drawn (no swapchain image); else nothing
    // No frames while the panel is hidden: ImGui's GLFW backend asks the X server for the
    // window's size, focus and pointer at every new frame, round trips a hidden panel
    // does not need. Until the next newFrame, ImGui wants neither the mouse nor the keys.
    void idle();
    // Draws the frame's widgets over swapchain image `image`, which must be in
    // COLOR_ATTACHMENT_OPTIMAL and stays there (FrameComposer owns the layouts).
    void record(VkCommandBuffer cmd, uint32_t image, VkExtent2D extent);
    bool wantsMouse() const;
    // ImGui edits text (a slider Ctrl+clicked to type a value): keys are for it alone.
    // Otherwise the viewer's keys work whether or not the panel has focus.
    bool typing() const;

private:
    void createFramebuffers(const platform::Swapchain& swapchain);
    void uploadFonts();

    const gpu::Device& device_;
    gpu::UniqueDescriptorPool pool_;
    UniqueRenderPass renderPass_;
    std::vector<UniqueFramebuffer> framebuffers_;
    bool open_ = false;  // a frame begun, not yet drawn or ended
    bool live_ = false;  // frames run since the last idle()
};

}  // namespace vkphong::viewer
