// Frames in flight for a batch capture: each slot has its own command buffer, fence and
// host readback buffer, so the CPU prepares and records frame N+1 (and hands frame N's
// pixels to the encoders) while the device renders. Submissions on the one queue run in
// order, and Renderer::record waits for the previous copy out of the colour target, so
// frames never overlap on the device; only the CPU work around them does.
#pragma once

#include "render/frame_parts.h"
#include "render/renderer.h"

#include "gpu/buffer.h"
#include "gpu/device.h"
#include "gpu/handle.h"

#include <cstddef>
#include <cstdint>
#include <deque>
#include <span>
#include <vector>

namespace vkphong::render {

class CaptureRing {
public:
    // `slots` frames in flight; `renderer` must have been made with framesInFlight >= slots.
    // A frame of more than `trianglesPerPart` triangles is drawn in parts (frame_parts.h).
    CaptureRing(const gpu::Device& device, const Renderer& renderer, uint32_t slots,
                uint64_t trianglesPerPart = kTrianglesPerPart);

    // Whether a frame must be collected before the next submit (every slot is busy).
    bool full() const { return pending_.size() == slots_.size(); }
    bool empty() const { return pending_.empty(); }

    // Records the frame and its copy to the host into a free slot, and submits them.
    // Precondition: !full().
    void submit(Renderer& renderer, const scene::DrawList& draws, const shader::FrameUniforms& frame);

    // Waits for the oldest submitted frame and returns its pixels (RGBA8, top row first,
    // rows tightly packed). They stay valid until the next submit.
    std::span<const uint8_t> collect();
    // With a renderer made with config.instruments: the instrument image of the frame
    // collect() returned last, read back in the same submission (Capture::readbackInstruments'
    // layout), valid as long as its pixels.
    std::span<const glm::uvec2> collectedInstruments() const;

private:
    struct Slot {
        VkCommandBuffer cmd = VK_NULL_HANDLE;  // freed with the pool
        gpu::UniqueFence fence;
        gpu::Buffer readback;
        gpu::Buffer instruments;  // config.instruments only
    };

    const gpu::Device& device_;
    VkExtent2D extent_;
    gpu::UniqueCommandPool commandPool_;
    std::vector<Slot> slots_;
    PartSubmitter parts_;           // a frame's parts but the last (frame_parts.h)
    std::deque<uint32_t> pending_;  // submitted, oldest first
    uint32_t next_ = 0;             // the slot the next submit uses
    const Slot* collected_ = nullptr;
};

}  // namespace vkphong::render
