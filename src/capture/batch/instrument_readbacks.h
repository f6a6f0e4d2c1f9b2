// A batch's instrument images (--output-depth, --output-ids) read back frame by frame,
// pipelined like the colour frames of render::CaptureRing: after the ring submits a
// frame, submit() copies its instrument image into this frame's own host buffer in a
// submission of its own; collect() waits for the oldest. The instrument pass ends in a
// barrier to every later transfer, and the next frame's pass waits for every earlier
// transfer before it clears the image, so the copies need no barrier of their own.
#pragma once

#include "gpu/buffer.h"
#include "gpu/device.h"
#include "gpu/handle.h"
#include "render/renderer.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <deque>
#include <span>
#include <vector>

namespace vkphong::capture {

class InstrumentReadbacks {
public:
    // `slots`: the ring's frames in flight. `renderer` must have config.instruments.
    InstrumentReadbacks(const gpu::Device& device, const render::Renderer& renderer, uint32_t slots);

    // Right after CaptureRing::submit of the frame, whose slot is free here too.
    void submit(const render::Renderer& renderer);
    // The oldest submitted frame's instruments (Capture::readbackInstruments' layout),
    // valid until the next submit.
    std::span<const glm::uvec2> collect();

private:
    struct Slot {
        VkCommandBuffer cmd = VK_NULL_HANDLE;  // freed with the pool
        gpu::UniqueFence fence;
        gpu::Buffer readback;
    };

    const gpu::Device& device_;
    VkExtent2D extent_;
    gpu::UniqueCommandPool commandPool_;
    std::vector<Slot> slots_;
    std::deque<uint32_t> pending_;  // submitted, oldest first
    uint32_t next_ = 0;
};

}  // namespace vkphong::capture
