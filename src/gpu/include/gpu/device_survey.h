// What `vkphong info` shows of the Vulkan devices: each one's listing and the limits
// that matter to vkphong, read through an instance of its own (validation as the
// environment asks) that is gone when the survey returns.
#pragma once

#include "gpu/device.h"

#include <string>
#include <utility>
#include <vector>

namespace vkphong::gpu {

struct DeviceSurvey {
    std::vector<DeviceCandidate> devices;  // as chooseDevice takes them
    std::vector<std::string> versions;     // per device, its Vulkan version: "1.3.255"
    // Per device, name and value: "maxPushConstantsSize", "128"; the sample counts "1, 4".
    std::vector<std::vector<std::pair<std::string, std::string>>> limits;
    bool validation = false;  // whether the instance had the validation layer
};

DeviceSurvey surveyDevices();

}  // namespace vkphong::gpu
