#include "viewer/presenter.h"

#include "gpu/check.h"
#include "gpu/commands.h"


namespace vkphong::viewer {

Presenter::Presenter(const gpu::Device& device, const platform::Window& window, VkSurfaceKHR surface, bool vsync)
    : device_(device),
      window_(window),
      swapchain_(std::make_unique<platform::Swapchain>(device, surface, window.framebufferSize(), vsync)),
      pool_(gpu::makeCommandPool(device)) {
    for (uint32_t i = 0; i < kFramesInFlight; ++i)
        slots_.push_back({gpu::allocateCommandBuffer(device.get(), pool_.get()), gpu::makeFence(device.get(), true),
                          gpu::makeSemaphore(device.get())});
    for (std::size_t i = 0; i < swapchain_->images().size(); ++i) rendered_.push_back(gpu::makeSemaphore(device.get()));
}

Presenter::~Presenter() { waitIdle(); }

void Presenter::waitIdle() const { device_.waitIdle(); }

void Presenter::recreate() {
    waitIdle();
    swapchain_->recreate(window_.framebufferSize());
    rendered_.clear();
    for (std::size_t i = 0; i < swapchain_->images().size(); ++i) rendered_.push_back(gpu::makeSemaphore(device_.get()));
    ++generation_;
}

std::optional<Presenter::Frame> Presenter::begin() {
    const VkExtent2D size = window_.framebufferSize();
    if (size.width == 0 || size.height == 0) return std::nullopt;  // minimised: nothing to draw
    const VkExtent2D current = swapchain_->extent();
    if (size.width != current.width || size.height != current.height) {
        recreate();
        return std::nullopt;
    }
    Slot& slot = slots_[next_];
    VkFence fence = slot.done.get();
    VK_CHECK(vkWaitForFences(device_.get(), 1, &fence, VK_TRUE, UINT64_MAX));

    uint32_t image = 0;
    const VkResult acquired = vkAcquireNextImageKHR(device_.get(), swapchain_->get(), UINT64_MAX,
                                                    slot.acquired.get(), VK_NULL_HANDLE, &image);
    if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
        recreate();
        return std::nullopt;
    }
    if (acquired != VK_SUBOPTIMAL_KHR) VK_CHECK(acquired);  // suboptimal still presents; fixed after
    VK_CHECK(vkResetFences(device_.get(), 1, &fence));
    gpu::beginCommands(slot.cmd);
    return Frame{next_, image, slot.cmd};
}

void Presenter::end(const Frame& frame) {
    Slot& slot = slots_[frame.slot];
    gpu::endCommands(frame.cmd);

    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = slot.acquired.get();
    // The first thing that touches the swapchain image: the copy into it, or the scene
    // pass drawing into it (Viewer::recordFrame).
    wait.stageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal.semaphore = rendered_[frame.image].get();
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkCommandBufferSubmitInfo cmd{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmd.commandBuffer = frame.cmd;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.waitSemaphoreInfoCount = 1;
    submit.pWaitSemaphoreInfos = &wait;
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmd;
    submit.signalSemaphoreInfoCount = 1;
    submit.pSignalSemaphoreInfos = &signal;
    VK_CHECK(vkQueueSubmit2(device_.queue(), 1, &submit, slot.done.get()));

    const VkSemaphore rendered = rendered_[frame.image].get();
    const VkSwapchainKHR swapchain = swapchain_->get();
    VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    present.waitSemaphoreCount = 1;
    present.pWaitSemaphores = &rendered;
    present.swapchainCount = 1;
    present.pSwapchains = &swapchain;
    present.pImageIndices = &frame.image;
    const VkResult presented = vkQueuePresentKHR(device_.queue(), &present);
    next_ = (next_ + 1) % kFramesInFlight;
    if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) {
        recreate();
        return;
    }
    VK_CHECK(presented);
}

}  // namespace vkphong::viewer
