#include "render/capture_ring.h"

#include "gpu/commands.h"
#include "gpu/image.h"
#include "gpu/memory.h"

#include <stdexcept>

namespace vkphong::render {

CaptureRing::CaptureRing(const gpu::Device& device, const Renderer& renderer, uint32_t slots,
                         uint64_t trianglesPerPart)
    : device_(device),
      extent_(renderer.extent()),
      commandPool_(gpu::makeCommandPool(device)),
      parts_(device, trianglesPerPart) {
    if (slots == 0) throw std::invalid_argument("CaptureRing: no slots");
    const VkDeviceSize pixels = VkDeviceSize(extent_.width) * extent_.height;
    const auto readback = [&](VkDeviceSize size) {
        return gpu::allocateFor(gpu::readbackBufferName(extent_),
                                [&] { return gpu::Buffer(device, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT); });
    };
    for (uint32_t i = 0; i < slots; ++i)
        slots_.push_back({gpu::allocateCommandBuffer(device.get(), commandPool_.get()),
                          gpu::makeFence(device.get(), false), readback(pixels * 4),
                          renderer.hasInstruments() ? readback(pixels * sizeof(glm::uvec2)) : gpu::Buffer()});
}

void CaptureRing::submit(Renderer& renderer, const scene::DrawList& draws, const shader::FrameUniforms& frame) {
    if (full()) throw std::logic_error("CaptureRing::submit with every slot busy");
    const uint32_t index = next_;
    Slot& slot = slots_[index];
    // Uniform slot `index`: free, like this one.
    const FramePart last = parts_.submitLeading(renderer, index, draws, frame);
    gpu::beginCommands(slot.cmd);
    renderer.record(slot.cmd, index, draws, frame, last);
    gpu::copyToHost(slot.cmd, renderer.colorImage(), extent_, slot.readback.get());
    if (slot.instruments.get()) gpu::copyToHost(slot.cmd, renderer.instrumentImage(), extent_, slot.instruments.get());
    gpu::endCommands(slot.cmd);

    gpu::submit(device_, slot.cmd, slot.fence.get());
    pending_.push_back(index);
    next_ = (next_ + 1) % uint32_t(slots_.size());
}

std::span<const uint8_t> CaptureRing::collect() {
    if (pending_.empty()) throw std::logic_error("CaptureRing::collect with nothing submitted");
    Slot& slot = slots_[pending_.front()];
    pending_.pop_front();
    gpu::waitAndReset(device_.get(), slot.fence.get());
    collected_ = &slot;
    return {reinterpret_cast<const uint8_t*>(slot.readback.data()), size_t(slot.readback.size())};
}

std::span<const glm::uvec2> CaptureRing::collectedInstruments() const {
    if (!collected_ || !collected_->instruments.get())
        throw std::logic_error("CaptureRing::collectedInstruments without instruments or a collected frame");
    return {reinterpret_cast<const glm::uvec2*>(collected_->instruments.data()),
            size_t(collected_->instruments.size() / sizeof(glm::uvec2))};
}

}  // namespace vkphong::render
