#include "gpu/device_survey.h"

#include "gpu/instance.h"

namespace vkphong::gpu {
namespace {

std::string versionText(uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
           std::to_string(VK_API_VERSION_PATCH(v));
}

std::string sampleCounts(VkSampleCountFlags flags) {
    std::string list;
    for (uint32_t n = 1; n <= 64; n *= 2)
        if (flags & n) list += (list.empty() ? "" : ", ") + std::to_string(n);
    return list;
}

std::vector<std::pair<std::string, std::string>> limitsOf(VkPhysicalDevice device) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(device, &props);
    const VkPhysicalDeviceLimits& l = props.limits;
    return {{"maxPushConstantsSize", std::to_string(l.maxPushConstantsSize)},
            {"maxUniformBufferRange", std::to_string(l.maxUniformBufferRange)},
            {"maxStorageBufferRange", std::to_string(l.maxStorageBufferRange)},
            {"maxBoundDescriptorSets", std::to_string(l.maxBoundDescriptorSets)},
            {"maxImageDimension2D", std::to_string(l.maxImageDimension2D)},
            {"framebuffer sample counts",
             sampleCounts(l.framebufferColorSampleCounts & l.framebufferDepthSampleCounts)}};
}

}  // namespace

DeviceSurvey surveyDevices() {
    const Instance instance({validationRequestedByEnvironment(), {}});
    DeviceSurvey survey;
    survey.devices = listDevices(instance.get());
    for (const DeviceCandidate& device : survey.devices) {
        survey.versions.push_back(versionText(device.apiVersion));
        survey.limits.push_back(limitsOf(device.handle));
    }
    survey.validation = instance.validation();
    return survey;
}

}  // namespace vkphong::gpu
