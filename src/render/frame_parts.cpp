#include "render/frame_parts.h"

#include "gpu/commands.h"

#include <chrono>
#include <stdexcept>

namespace vkphong::render {

PartSubmitter::PartSubmitter(const gpu::Device& device, uint64_t trianglesPerPart)
    : device_(device), trianglesPerPart_(trianglesPerPart) {
    if (trianglesPerPart == 0) throw std::invalid_argument("PartSubmitter: parts of no triangles");
}

PartSubmitter::~PartSubmitter() {
    // The command buffers go with the pool: not while the device may still read them.
    for (const Buffer& b : buffers_) {
        VkFence fence = b.fence.get();
        if (b.pending) vkWaitForFences(device_.get(), 1, &fence, VK_TRUE, UINT64_MAX);
    }
}

void PartSubmitter::waitFor(uint32_t buffer) {
    Buffer& b = buffers_[buffer];
    if (!b.pending) return;
    gpu::waitAndReset(device_.get(), b.fence.get());
    b.pending = false;
}

FramePart PartSubmitter::submitLeading(Renderer& renderer, uint32_t slot, const scene::DrawList& draws,
                                       const shader::FrameUniforms& frame) {
    recordSeconds_ = 0;
    const uint64_t total = renderer.primitiveCount(draws);
    if (total <= trianglesPerPart_) return {};
    if (!commandPool_) {
        commandPool_ = gpu::makeCommandPool(device_);
        for (Buffer& b : buffers_) {
            b.cmd = gpu::allocateCommandBuffer(device_.get(), commandPool_.get());
            b.fence = gpu::makeFence(device_.get(), false);
        }
    }
    const uint64_t last = (total - 1) / trianglesPerPart_;  // the last part's number
    for (uint64_t part = 0; part < last; ++part) {
        const uint32_t index = uint32_t(part % buffers_.size());
        waitFor(index);  // the part before the previous one: at most two queued
        Buffer& b = buffers_[index];
        const auto start = std::chrono::steady_clock::now();
        gpu::beginCommands(b.cmd);
        renderer.record(b.cmd, slot, draws, frame, {part * trianglesPerPart_, (part + 1) * trianglesPerPart_});
        gpu::endCommands(b.cmd);
        recordSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        gpu::submit(device_, b.cmd, b.fence.get());
        b.pending = true;
    }
    // Part last - 2, the older of the two queued: the caller's last part is then the
    // second one queued.
    waitFor(uint32_t(last % buffers_.size()));
    return {last * trianglesPerPart_, total};
}

}  // namespace vkphong::render
