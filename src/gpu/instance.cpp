#include "gpu/instance.h"

#include "gpu/check.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

namespace vkphong::gpu {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

// The layer (1.3.239) sends each debugPrintfEXT as an INFO message with the id
// "UNASSIGNED-DEBUG-PRINTF" (later layers: "WARNING-DEBUG-PRINTF") and the text
// "Validation Information: [ ID ] Object 0: ...; | MessageID = 0x92394c89 | TEXT".
bool isShaderPrintf(const VkDebugUtilsMessengerCallbackDataEXT* data) {
    return data->pMessageIdName && std::strstr(data->pMessageIdName, "DEBUG-PRINTF");
}

std::string_view printfText(std::string_view message) {
    const std::size_t id = message.find("| MessageID = ");
    const std::size_t bar = id == std::string_view::npos ? id : message.find(" | ", id + 2);
    return bar == std::string_view::npos ? message : message.substr(bar + 3);
}

VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT type,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data,
                                              void* user) {
    // GENERAL messages are loader chatter (PITFALLS.md). VALIDATION findings are errors of
    // ours and are counted; PERFORMANCE hints (e.g. a custom vertex shader that does not
    // read the normal) are shown but do not fail a run. Shader printf is INFO: only an
    // instance made for it asks for INFO, and hands those to its sink.
    auto* messages = static_cast<Instance::Messages*>(user);
    // (Its warnings, such as "message was truncated", stay validation messages.)
    if (messages->shaderPrintf && severity == VK_DEBUG_UTILS_MESSAGE_SEVERITY_INFO_BIT_EXT && isShaderPrintf(data)) {
        messages->shaderPrintf(printfText(data->pMessage));
        return VK_FALSE;
    }
    if (severity < VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) return VK_FALSE;
    if (type & VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT) {
        messages->count.fetch_add(1);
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

VkDebugUtilsMessengerCreateInfoEXT messengerInfo(Instance::Messages* messages) {
    VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    // Without INFO the layer's printf never reaches the callback (measured: the first
    // try of shader printf printed nothing for this reason, PITFALLS.md).
    info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT |
                           (messages->shaderPrintf ? VK_DEBUG_UTILS_MESSAGE_SEVERITY_INFO_BIT_EXT : 0);
    info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    info.pfnUserCallback = onDebugMessage;
    info.pUserData = messages;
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
    messages_->shaderPrintf = options.shaderPrintf;
    const bool layer = options.validation || options.shaderPrintf;
    if (layer) {
        if (!layerAvailable(kValidationLayer))
            throw std::runtime_error(
                std::string(options.validation ? "validation" : "shader printf") +
                " requested but VK_LAYER_KHRONOS_validation is not installed "
                "(Debian: vulkan-validationlayers)");
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }

    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "vkphong";
    app.apiVersion = VK_API_VERSION_1_3;

    // Chained into the create info, the messenger also sees instance creation itself.
    VkDebugUtilsMessengerCreateInfoEXT debug = messengerInfo(messages_.get());
    // The layer's printf is a validation feature, asked for in the instance's pNext.
    const VkValidationFeatureEnableEXT enable = VK_VALIDATION_FEATURE_ENABLE_DEBUG_PRINTF_EXT;
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT, &debug};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = &enable;
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pNext = options.shaderPrintf ? static_cast<const void*>(&features) : layer ? &debug : nullptr;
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

    if (layer) {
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
