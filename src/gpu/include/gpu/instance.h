// The Vulkan instance, with the Khronos validation layer and a debug messenger when
// asked for. It needs no window: surface extensions are only added by the viewer.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>
#include <vulkan/vulkan.h>

namespace vkphong::gpu {

// No Vulkan device vkphong can use (exit status 1).
class NoDeviceError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Receives what one debugPrintfEXT call printed (the text alone, no layer prefix).
using PrintfSink = std::function<void(std::string_view text)>;

struct InstanceOptions {
    bool validation = false;                // enable VK_LAYER_KHRONOS_validation
    std::vector<const char*> extensions;    // e.g. the ones GLFW needs for a surface
    // Set: the layer's debug printf (VK_VALIDATION_FEATURE_ENABLE_DEBUG_PRINTF_EXT; it
    // turns the layer on) hands each shader printf to this sink instead of to
    // "vkphong: validation:" lines. The layer instruments every shader that calls
    // debugPrintfEXT, so it is for a pass of its own (render/pixel_printf.h).
    PrintfSink shaderPrintf;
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
    int validationMessages() const { return messages_->count.load(); }

    // What the messenger needs: where it counts, and where shader printf goes.
    struct Messages {
        std::atomic<int> count{0};
        PrintfSink shaderPrintf;
    };

private:
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    std::unique_ptr<Messages> messages_ = std::make_unique<Messages>();
};

}  // namespace vkphong::gpu
