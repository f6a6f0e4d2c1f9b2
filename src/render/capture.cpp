#include "render/capture.h"

#include "gpu/commands.h"
#include "gpu/image.h"
#include "gpu/memory.h"

#include <chrono>
#include <stdexcept>

namespace vkphong::render {

Capture::Capture(const gpu::Device& device, uint64_t trianglesPerPart)
    : device_(device),
      commandPool_(gpu::makeCommandPool(device)),
      cmd_(gpu::allocateCommandBuffer(device.get(), commandPool_.get())),
      parts_(device, trianglesPerPart) {}

void Capture::render(Renderer& renderer, const scene::DrawList& draws, const shader::FrameUniforms& frame) {
    using Clock = std::chrono::steady_clock;
    const auto seconds = [](Clock::duration d) { return std::chrono::duration<double>(d).count(); };
    const auto start = Clock::now();
    const FramePart last = parts_.submitLeading(renderer, 0, draws, frame);
    const auto leading = Clock::now();
    gpu::beginCommands(cmd_);
    renderer.record(cmd_, 0, draws, frame, last);
    gpu::endCommands(cmd_);
    const auto recorded = Clock::now();
    gpu::submitAndWait(device_, cmd_);
    lastRender_.record = parts_.recordSeconds() + seconds(recorded - leading);
    lastRender_.gpu = seconds(Clock::now() - start) - lastRender_.record;
}

std::span<const uint8_t> Capture::readback(const Renderer& renderer) {
    const VkExtent2D extent = renderer.extent();
    const VkDeviceSize size = VkDeviceSize(extent.width) * extent.height * 4;
    if (readback_.size() != size)
        readback_ = gpu::allocateFor(gpu::readbackBufferName(extent),
                                     [&] { return gpu::Buffer(device_, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT); });
    gpu::beginCommands(cmd_);
    gpu::copyToHost(cmd_, renderer.colorImage(), extent, readback_.get());
    gpu::endCommands(cmd_);
    gpu::submitAndWait(device_, cmd_);
    return {reinterpret_cast<const uint8_t*>(readback_.data()), size};
}

std::span<const glm::uvec2> Capture::readbackInstruments(const Renderer& renderer) {
    if (!renderer.hasInstruments()) throw std::logic_error("Capture::readbackInstruments without instruments");
    const VkExtent2D extent = renderer.extent();
    const VkDeviceSize pixels = VkDeviceSize(extent.width) * extent.height;
    if (instrumentReadback_.size() != pixels * sizeof(glm::uvec2))
        instrumentReadback_ = gpu::allocateFor(gpu::readbackBufferName(extent), [&] {
            return gpu::Buffer(device_, pixels * sizeof(glm::uvec2), VK_BUFFER_USAGE_TRANSFER_DST_BIT);
        });
    gpu::beginCommands(cmd_);
    gpu::copyToHost(cmd_, renderer.instrumentImage(), extent, instrumentReadback_.get());
    gpu::endCommands(cmd_);
    gpu::submitAndWait(device_, cmd_);
    return {reinterpret_cast<const glm::uvec2*>(instrumentReadback_.data()), pixels};
}

const shader::GpuProbe& Capture::probe(Renderer& renderer, const scene::DrawList& draws,
                                       const shader::FrameUniforms& frame, const ProbeTarget& target) {
    gpu::beginCommands(cmd_);
    renderer.recordProbe(cmd_, 0, draws, frame, target);
    gpu::endCommands(cmd_);
    gpu::submitAndWait(device_, cmd_);
    return renderer.probeResult();
}

}  // namespace vkphong::render
