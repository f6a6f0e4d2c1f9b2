// The Vulkan instance, with the Khronos validation layer and a debug messenger when
// asked for. It needs no window: surface extensions are only added by the viewer.
#pragma once

#include <atomic>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace vkphong::gpu {

// No Vulkan device vkphong can use (exit status 1).
class NoDeviceError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct InstanceOptions {
    bool validation = false;                // enable VK_LAYER_KHRONOS_validation
    std::vector<const char*> extensions;    // e.g. the ones GLFW needs for a surface
};

// True when VKPHONG_VALIDATION is set to something other than "" or "0".
bool validationRequestedByEnvironment();

class Instance {
public:
    explicit Instance(const InstanceOptions& options);
    ~Instance();
    Instance(const Instance&) = delete;
    Instance& operator=(const Instance&) = delete;

    VkInstance get() const { return instance_; }
    bool validation() const { return messenger_ != VK_NULL_HANDLE; }
    // Validation messages of warning or error severity so far (performance hints not counted).
    int validationMessages() const { return messages_->load(); }

private:
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    std::unique_ptr<std::atomic<int>> messages_ = std::make_unique<std::atomic<int>>(0);
};

}  // namespace vkphong::gpu
