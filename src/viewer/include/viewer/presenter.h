// Frames in flight on a swapchain: per frame a command buffer, a fence and an
// "image acquired" semaphore; per swapchain image a "rendering done" semaphore.
// Recreates the swapchain on resize and when presentation says it is out of date.
#pragma once

#include "gpu/device.h"
#include "gpu/handle.h"
#include "platform/swapchain.h"
#include "platform/window.h"

#include <memory>
#include <optional>
#include <vector>

namespace vkphong::viewer {

class Presenter {
public:
    static constexpr uint32_t kFramesInFlight = 2;

    Presenter(const gpu::Device& device, const platform::Window& window, VkSurfaceKHR surface, bool vsync);
    ~Presenter();

    struct Frame {
        uint32_t slot;   // which frame in flight: picks the per-frame uniform buffer
        uint32_t image;  // swapchain image index
        VkCommandBuffer cmd;
    };
    // Waits for the slot's previous frame, then acquires an image and begins its command
    // buffer. Nothing (and no frame) when the window is minimised or the swapchain had
    // to be recreated: call again on the next loop.
    std::optional<Frame> begin();
    // Ends, submits and presents the frame.
    void end(const Frame& frame);
    // Waits until the device has finished every frame in flight: the viewer's one way
    // of waiting for the GPU (reloads, screenshots, swapchain recreation, teardown).
    void waitIdle() const;

    const platform::Swapchain& swapchain() const { return *swapchain_; }
    // Incremented each time the swapchain is recreated, so users rebuild what depends on it.
    uint64_t generation() const { return generation_; }

private:
    void recreate();

    struct Slot {
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        gpu::UniqueFence done;
        gpu::UniqueSemaphore acquired;
    };

    const gpu::Device& device_;
    const platform::Window& window_;
    std::unique_ptr<platform::Swapchain> swapchain_;
    gpu::UniqueCommandPool pool_;
    std::vector<Slot> slots_;
    std::vector<gpu::UniqueSemaphore> rendered_;  // one per swapchain image
    uint32_t next_ = 0;
    uint64_t generation_ = 0;
};

}  // namespace vkphong::viewer
