// Physical device choice and the logical device: one graphics queue, Vulkan 1.3
// with dynamic rendering and synchronization2. Needs no window or surface.
#pragma once

#include "gpu/instance.h"

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>
#include <vulkan/vulkan.h>

namespace vkphong::gpu {

// A device filter that matches none of the devices (bad input: exit status 2):
// "device \"voodoo\": no usable Vulkan device matches (devices: ...)". The caller names
// where the filter came from (the command line's --device) with filter() and problem().
class DeviceNotFoundError : public std::runtime_error {
public:
    DeviceNotFoundError(std::string_view filter, const std::string& problem)
        : std::runtime_error("device \"" + std::string(filter) + "\": " + problem), filter_(filter), problem_(problem) {}
    const std::string& filter() const { return filter_; }
    const std::string& problem() const { return problem_; }

private:
    std::string filter_, problem_;
};

struct DeviceCandidate {
    VkPhysicalDevice handle = VK_NULL_HANDLE;
    std::string name;
    VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
    uint32_t apiVersion = 0;
    bool usable = false;  // Vulkan 1.3 and a graphics queue
};

std::vector<DeviceCandidate> listDevices(VkInstance instance);
const char* deviceTypeName(VkPhysicalDeviceType type);

// Index of the device to use. A filter of digits is an index as `vkphong info` lists
// the devices; any other filter picks the first usable device whose name contains it
// as whole words, case-insensitively ("llvmpipe", "LLVM 15"; not "pipe", not the "0"
// of "15.0.6"). Without a filter, the first usable by preference: discrete,
// integrated, virtual GPU, then CPU (lavapipe). Throws the errors above.
std::size_t chooseDevice(std::span<const DeviceCandidate> devices, std::string_view nameFilter);

struct DeviceOptions {
    std::string nameFilter;                // an index or words of a name, as chooseDevice takes it
    std::vector<const char*> extensions;   // e.g. VK_KHR_swapchain for the viewer
    VkSurfaceKHR presentSurface = VK_NULL_HANDLE;  // the queue must also present to it
};

class Device {
public:
    Device(const Instance& instance, const DeviceOptions& options);
    ~Device();
    Device(const Device&) = delete;
    Device& operator=(const Device&) = delete;

    VkDevice get() const { return device_; }
    VkPhysicalDevice physical() const { return physical_; }
    VkQueue queue() const { return queue_; }
    uint32_t queueFamily() const { return queueFamily_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    const VkPhysicalDeviceMemoryProperties& memoryProperties() const { return memory_; }

    // A memory type index allowed by `typeBits` with all `flags`; throws if none.
    uint32_t memoryType(uint32_t typeBits, VkMemoryPropertyFlags flags) const;
    void waitIdle() const;

private:
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceMemoryProperties memory_{};
};

}  // namespace vkphong::gpu
