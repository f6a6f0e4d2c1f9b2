#include "info.h"

#include "common_options.h"
#include "png_info.h"

#include "capture/errors.h"

#include "gpu/device.h"
#include "gpu/instance.h"

#include <cstdio>
#include <string>

using namespace vkphong::capture;

namespace vkphong::app {
namespace {

std::string version(uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
           std::to_string(VK_API_VERSION_PATCH(v));
}

std::string sampleCounts(VkSampleCountFlags flags) {
    std::string list;
    for (uint32_t n = 1; n <= 64; n *= 2)
        if (flags & n) list += (list.empty() ? "" : ", ") + std::to_string(n);
    return list;
}

void printLimits(const VkPhysicalDeviceLimits& l) {
    std::printf("limits:\n");
    std::printf("  maxPushConstantsSize           %u\n", l.maxPushConstantsSize);
    std::printf("  maxUniformBufferRange          %u\n", l.maxUniformBufferRange);
    std::printf("  maxStorageBufferRange          %u\n", l.maxStorageBufferRange);
    std::printf("  maxBoundDescriptorSets         %u\n", l.maxBoundDescriptorSets);
    std::printf("  maxImageDimension2D            %u\n", l.maxImageDimension2D);
    std::printf("  framebuffer sample counts      %s\n",
                sampleCounts(l.framebufferColorSampleCounts & l.framebufferDepthSampleCounts).c_str());
}

}  // namespace

int runInfo(const std::string& deviceFilter) {
    gpu::Instance instance({gpu::validationRequestedByEnvironment(), {}});
    const auto devices = gpu::listDevices(instance.get());
    std::printf("devices:\n");
    for (std::size_t i = 0; i < devices.size(); ++i)
        std::printf("  [%zu] %s (%s, Vulkan %s)%s\n", i, devices[i].name.c_str(), gpu::deviceTypeName(devices[i].type),
                    version(devices[i].apiVersion).c_str(), devices[i].usable ? "" : " - unusable: needs Vulkan 1.3");
    const std::size_t chosen = gpu::chooseDevice(devices, deviceFilter);
    std::printf("chosen: [%zu] %s\n", chosen, devices[chosen].name.c_str());
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(devices[chosen].handle, &props);
    printLimits(props.limits);
    std::printf("validation layer: %s\n", instance.validation() ? "on" : "off (--validate or VKPHONG_VALIDATION=1)");
    return kExitOk;
}

int runInfo(const InfoOptions& info) { return info.file.empty() ? runInfo(info.device) : runPngInfo(info.file); }

void addInfoCommand(CLI::App& app, InfoOptions& info, std::filesystem::path& confine) {
    CLI::App* cmd = app.add_subcommand("info", "List Vulkan devices, the one chosen, and its limits; "
                                               "or, given a PNG, print its vkphong metadata");
    cmd->add_option("--device", info.device, "Device name substring to choose");
    cmd->add_option("file", info.file, "A PNG whose vkphong metadata to print (then no device is listed)");
    addConfineOption(*cmd, confine);
}

}  // namespace vkphong::app
