// The Vulkan instance and device of one capture. Making them is most of a small capture's
// start-up on lavapipe (loading and relocating LLVM, the device's set-up: about 55 ms of
// 170 warm, docs/performance.md) and needs nothing from the scene but the --device filter,
// so they can be made on a thread of their own while the scene loads. Whatever that thread
// throws is rethrown by wait(), which the capture calls only once every input has been
// checked: a broken scene still gives its own message and exit status, with no Vulkan
// driver at all or a --device that matches nothing.
#pragma once

#include "timings.h"

#include "gpu/device.h"
#include "gpu/instance.h"

#include <future>
#include <memory>

namespace vkphong::capture {

class CaptureGpu {
public:
    // Starts making the instance and then the device, on a thread of its own if `early`,
    // else on the calling thread within wait(), as before (validation and shader printf
    // ask for that: their messages then come where they always have).
    CaptureGpu(const gpu::InstanceOptions& instance, const gpu::DeviceOptions& device, bool early);

    // Both made, or the thread's error; marks "instance" and "device": the time this
    // thread waited for each (none for what was done while it loaded the scene).
    void wait(PhaseTimer& timer);

    const gpu::Instance& instance() const { return *made_.instance; }
    const gpu::Device& device() const { return *made_.device; }
    // Destroys the device (the instance stays, for its validation count).
    void releaseDevice() { made_.device.reset(); }

private:
    struct Made {
        std::unique_ptr<gpu::Instance> instance;
        std::unique_ptr<gpu::Device> device;
        PhaseTimer::Clock::time_point instanceDone;
    };
    static Made make(const gpu::InstanceOptions& instance, const gpu::DeviceOptions& device);

    std::future<Made> making_;
    Made made_;
};

}  // namespace vkphong::capture
