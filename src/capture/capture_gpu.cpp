#include "capture_gpu.h"

namespace vkphong::capture {

CaptureGpu::CaptureGpu(const gpu::InstanceOptions& instance, const gpu::DeviceOptions& device, bool early)
    // Copies: the thread may outlive the caller's options while the caller unwinds.
    : making_(std::async(early ? std::launch::async : std::launch::deferred, make, instance, device)) {}

CaptureGpu::Made CaptureGpu::make(const gpu::InstanceOptions& instance, const gpu::DeviceOptions& device) {
    Made made;
    made.instance = std::make_unique<gpu::Instance>(instance);
    made.instanceDone = PhaseTimer::Clock::now();
    made.device = std::make_unique<gpu::Device>(*made.instance, device);
    return made;
}

void CaptureGpu::wait(PhaseTimer& timer) {
    made_ = making_.get();
    timer.markAt("instance", made_.instanceDone);
    timer.mark("device");
}

}  // namespace vkphong::capture
