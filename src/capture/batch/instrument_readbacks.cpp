#include "batch/instrument_readbacks.h"

#include "gpu/commands.h"
#include "gpu/image.h"
#include "gpu/memory.h"

#include <stdexcept>

namespace vkphong::capture {

InstrumentReadbacks::InstrumentReadbacks(const gpu::Device& device, const render::Renderer& renderer, uint32_t slots)
    : device_(device), extent_(renderer.extent()), commandPool_(gpu::makeCommandPool(device)) {
    if (!renderer.hasInstruments()) throw std::logic_error("InstrumentReadbacks without config.instruments");
    const VkDeviceSize size = VkDeviceSize(extent_.width) * extent_.height * sizeof(glm::uvec2);
    for (uint32_t i = 0; i < slots; ++i)
        slots_.push_back({gpu::allocateCommandBuffer(device.get(), commandPool_.get()),
                          gpu::makeFence(device.get(), false),
                          gpu::allocateFor(gpu::readbackBufferName(extent_), [&] {
                              return gpu::Buffer(device, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
                          })});
}

void InstrumentReadbacks::submit(const render::Renderer& renderer) {
    if (pending_.size() == slots_.size()) throw std::logic_error("InstrumentReadbacks::submit with every slot busy");
    Slot& slot = slots_[next_];
    gpu::beginCommands(slot.cmd);
    gpu::copyToHost(slot.cmd, renderer.instrumentImage(), extent_, slot.readback.get());
    gpu::endCommands(slot.cmd);
    gpu::submit(device_, slot.cmd, slot.fence.get());
    pending_.push_back(next_);
    next_ = (next_ + 1) % uint32_t(slots_.size());
}

std::span<const glm::uvec2> InstrumentReadbacks::collect() {
    if (pending_.empty()) throw std::logic_error("InstrumentReadbacks::collect with nothing submitted");
    Slot& slot = slots_[pending_.front()];
    pending_.pop_front();
    gpu::waitAndReset(device_.get(), slot.fence.get());
    return {reinterpret_cast<const glm::uvec2*>(slot.readback.data()),
            std::size_t(extent_.width) * extent_.height};
}

}  // namespace vkphong::capture
