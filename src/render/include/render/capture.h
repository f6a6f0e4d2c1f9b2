// Headless frames for `vkphong capture` and the tests: a Renderer's frame recorded,
// submitted and waited for, then its colour target copied to a host buffer. The
// viewer records into its own per-frame command buffers and needs none of this.
#pragma once

#include "render/frame_parts.h"
#include "render/renderer.h"

#include "gpu/buffer.h"
#include "gpu/device.h"
#include "gpu/handle.h"

#include <cstdint>
#include <span>

namespace vkphong::render {

class Capture {
public:
    // A frame of more than `trianglesPerPart` triangles is drawn in parts (frame_parts.h).
    explicit Capture(const gpu::Device& device, uint64_t trianglesPerPart = kTrianglesPerPart);

    // Records the frame into `renderer`'s colour target with uniform slot 0, submits it
    // and waits for it.
    void render(Renderer& renderer, const scene::DrawList& draws, const shader::FrameUniforms& frame);

    // The last render() in two, seconds: recording its command buffers (pipelines made
    // on first use included) and the rest, submitting and waiting for the device. A
    // frame in parts records a part while the device draws the one before, so the
    // device's time hidden behind recording counts as recording.
    struct RenderTimes {
        double record = 0, gpu = 0;
    };
    const RenderTimes& lastRender() const { return lastRender_; }

    // `renderer`'s colour target after render(): its bytes (RGBA8 with the default
    // format), top row first, rows tightly packed. A step of its own so that capture's
    // --timings reports rendering and reading back apart. The bytes live in a host
    // buffer this object keeps: valid until the next readback.
    std::span<const uint8_t> readback(const Renderer& renderer);

    // With config.instruments, after render(): the instrument image, per pixel x the
    // covering draw's index + 1 (0: background) and y its eye depth's float bits
    // (+infinity for background), top row first. Valid until the next readback.
    std::span<const glm::uvec2> readbackInstruments(const Renderer& renderer);

    // After render() of the same draws and frame: the probe of `target`, submitted and
    // waited for (Renderer::recordProbe); target.z of the result is 1 if it matched.
    const shader::GpuProbe& probe(Renderer& renderer, const scene::DrawList& draws,
                                  const shader::FrameUniforms& frame, const ProbeTarget& target);

private:
    const gpu::Device& device_;
    gpu::UniqueCommandPool commandPool_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;  // freed with the pool
    PartSubmitter parts_;
    gpu::Buffer readback_;                  // made on first readback, again when the size changes
    gpu::Buffer instrumentReadback_;        // the same, for the instrument image
    RenderTimes lastRender_;
};

}  // namespace vkphong::render
