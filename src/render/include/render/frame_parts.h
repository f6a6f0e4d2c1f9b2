// A frame of many triangles drawn in parts, each part its own submission. lavapipe
// vertex-shades and bins a submission's triangles on its queue thread faster than its
// rasterizer threads consume them, so with one submission it keeps nearly every binned
// triangle of a large model at once: for a million triangles about 130 MiB of fresh pages,
// whose faults and zeroing were a third of the draw's time on this VM. With at most two
// parts queued it keeps two parts binned and reuses their memory. The parts are drawn in
// order into the same targets, so the image is the same, pixel for pixel
// (tests/render/frame_parts_test.cpp). Capture and the batch's ring use it; the viewer
// draws whole frames, which overlap on the device where parts would serialise them
// (slower frames once the memory is warm). docs/performance.md has the figures.
#pragma once

#include "render/renderer.h"

#include "gpu/device.h"
#include "gpu/handle.h"

#include <array>
#include <cstdint>

namespace vkphong::render {

// Triangles per part: measured on the 1M-triangle bench models (docs/performance.md).
// Parts of 8K and 16K gave the shortest draw and the lowest peak, 64K a little less of
// both, 256K little; below 16K the gain flattens while the submissions multiply.
constexpr uint64_t kTrianglesPerPart = 16384;

class PartSubmitter {
public:
    explicit PartSubmitter(const gpu::Device& device, uint64_t trianglesPerPart = kTrianglesPerPart);
    ~PartSubmitter();
    PartSubmitter(const PartSubmitter&) = delete;
    PartSubmitter& operator=(const PartSubmitter&) = delete;

    // Records and submits every part of the frame but the last, each on its own, with
    // uniform slot `slot`, waiting so that at most two are queued; returns the last part
    // (the whole frame if it has one part), which the caller records into its own command
    // buffer with what follows the drawing and submits after these.
    FramePart submitLeading(Renderer& renderer, uint32_t slot, const scene::DrawList& draws,
                            const shader::FrameUniforms& frame);
    // Seconds the last submitLeading spent recording (the rest was submitting and
    // waiting): capture's --timings tells recording and the device apart with it.
    double recordSeconds() const { return recordSeconds_; }

private:
    void waitFor(uint32_t buffer);

    struct Buffer {
        VkCommandBuffer cmd = VK_NULL_HANDLE;  // freed with the pool
        gpu::UniqueFence fence;
        bool pending = false;  // submitted, fence not yet waited for
    };

    const gpu::Device& device_;
    uint64_t trianglesPerPart_;
    gpu::UniqueCommandPool commandPool_;
    std::array<Buffer, 2> buffers_;  // made on the first frame with more than one part
    double recordSeconds_ = 0;
};

}  // namespace vkphong::render
