#include "gpu/instance.h"

#include "gpu/check.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace vkphong::gpu {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT type,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data,
                                              void* user) {
    // GENERAL messages are loader chatter (PITFALLS.md). VALIDATION findings are errors of
    // ours and are counted; PERFORMANCE hints (e.g. a custom vertex shader that does not
    // read the normal) are shown but do not fail a run.
    if (severity < VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) return VK_FALSE;
    if (type & VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT) {
        static_cast<std::atomic<int>*>(user)->fetch_add(1);
        std::fprintf(stderr, "vkphong: validation: %s\n", data->pMessage);
    } else if (type & VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT) {
        std::fprintf(stderr, "vkphong: performance hint: %s\n", data->pMessage);
    }
    return VK_FALSE;
}

bool layerAvailable(const char* name) {
    uint32_t count = 0;
    VK_CHECK(vkEnumerateInstanceLayerProperties(&count, nullptr));
    std::vector<VkLayerProperties> layers(count);
    VK_CHECK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
    for (const auto& layer : layers)
        if (std::strcmp(layer.layerName, name) == 0) return true;
    return false;
}

VkDebugUtilsMessengerCreateInfoEXT messengerInfo(std::atomic<int>* counter) {
    VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    info.pfnUserCallback = onDebugMessage;
    info.pUserData = counter;
    return info;
}

}  // namespace

bool validationRequestedByEnvironment() {
    const char* value = std::getenv("VKPHONG_VALIDATION");
    return value && *value && std::strcmp(value, "0") != 0;
}

Instance::Instance(const InstanceOptions& options) {
    std::vector<const char*> extensions = options.extensions;
    std::vector<const char*> layers;
    if (options.validation) {
        if (!layerAvailable(kValidationLayer))
            throw std::runtime_error(
                "validation requested but VK_LAYER_KHRONOS_validation is not installed "
                "(Debian: vulkan-validationlayers)");
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }

    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "vkphong";
    app.apiVersion = VK_API_VERSION_1_3;

    // Chained into the create info, the messenger also sees instance creation itself.
    VkDebugUtilsMessengerCreateInfoEXT debug = messengerInfo(messages_.get());
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pNext = options.validation ? &debug : nullptr;
    info.pApplicationInfo = &app;
    info.enabledLayerCount = static_cast<uint32_t>(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    const VkResult created = vkCreateInstance(&info, nullptr, &instance_);
    if (created == VK_ERROR_INCOMPATIBLE_DRIVER)  // what the loader says when it finds no driver
        throw NoDeviceError("no Vulkan device found: the loader found no Vulkan 1.3 driver "
                            "(is one installed? Debian: mesa-vulkan-drivers)");
    VK_CHECK(created);

    if (options.validation) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
        if (!create || create(instance_, &debug, nullptr, &messenger_) != VK_SUCCESS) {
            vkDestroyInstance(instance_, nullptr);
            throw std::runtime_error("cannot create the validation debug messenger");
        }
    }
}

Instance::~Instance() {
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        destroy(instance_, messenger_, nullptr);
    }
    vkDestroyInstance(instance_, nullptr);
}

}  // namespace vkphong::gpu
