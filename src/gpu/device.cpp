#include "gpu/device.h"

#include "gpu/check.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <optional>

namespace vkphong::gpu {
namespace {

// A family that draws (and presents to `surface`, when one is given).
std::optional<uint32_t> graphicsQueueFamily(VkPhysicalDevice device, VkSurfaceKHR surface = VK_NULL_HANDLE) {
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
    for (uint32_t i = 0; i < count; ++i) {
        VkBool32 presents = VK_TRUE;
        if (surface) VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(device, i, surface, &presents));
        if ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) && presents) return i;
    }
    return std::nullopt;
}

std::string lower(std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

bool isWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }

// Whether `phrase` occurs in `name` (both lower case) with no letter or digit joined to
// either end: "llvmpipe" and "llvm" match "llvmpipe (llvm 15.0.6)", "0" and "pipe" do not.
bool containsWords(const std::string& name, const std::string& phrase) {
    for (std::size_t at = name.find(phrase); at != std::string::npos; at = name.find(phrase, at + 1)) {
        const std::size_t end = at + phrase.size();
        const bool startsWord = at == 0 || !isWordChar(name[at - 1]) || !isWordChar(phrase.front());
        const bool endsWord = end == name.size() || !isWordChar(name[end]) || !isWordChar(phrase.back());
        if (startsWord && endsWord) return true;
    }
    return false;
}

// A filter "1": an index as `vkphong info` lists the devices.
std::optional<std::size_t> indexOf(std::string_view text) {
    const auto digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
    if (text.empty() || text.size() > 4 || !std::all_of(text.begin(), text.end(), digit)) return std::nullopt;
    return std::stoul(std::string(text));
}

std::string namesOf(std::span<const DeviceCandidate> devices) {
    std::string names;
    for (const auto& d : devices) names += (names.empty() ? "" : ", ") + ("\"" + d.name + "\"");
    return names.empty() ? "none" : names;
}

}  // namespace

std::vector<DeviceCandidate> listDevices(VkInstance instance) {
    uint32_t count = 0;
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
    std::vector<VkPhysicalDevice> handles(count);
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, handles.data()));
    std::vector<DeviceCandidate> devices;
    for (VkPhysicalDevice handle : handles) {
        VkPhysicalDeviceProperties props;
        vkGetPhysicalDeviceProperties(handle, &props);
        devices.push_back({handle, props.deviceName, props.deviceType, props.apiVersion,
                           props.apiVersion >= VK_API_VERSION_1_3 && graphicsQueueFamily(handle)});
    }
    return devices;
}

const char* deviceTypeName(VkPhysicalDeviceType type) {
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
    default: return "other";
    }
}

std::size_t chooseByFilter(std::span<const DeviceCandidate> devices, std::string_view filter) {
    if (const std::optional<std::size_t> index = indexOf(filter)) {
        if (*index >= devices.size())
            throw DeviceNotFoundError(filter, "no device [" + std::to_string(*index) + "] (devices: " +
                                                  namesOf(devices) + ")");
        if (!devices[*index].usable)
            throw DeviceNotFoundError(filter, "device [" + std::to_string(*index) + "] " + devices[*index].name +
                                                  " is not usable: it needs Vulkan 1.3 and a graphics queue");
        return *index;
    }
    for (std::size_t i = 0; i < devices.size(); ++i)
        if (devices[i].usable && containsWords(lower(devices[i].name), lower(filter))) return i;
    throw DeviceNotFoundError(filter, "no usable Vulkan device matches (devices: " + namesOf(devices) + ")");
}

std::size_t chooseDevice(std::span<const DeviceCandidate> devices, std::string_view nameFilter) {
    if (!nameFilter.empty()) return chooseByFilter(devices, nameFilter);
    constexpr std::array preference{VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU,
                                    VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU, VK_PHYSICAL_DEVICE_TYPE_CPU,
                                    VK_PHYSICAL_DEVICE_TYPE_OTHER};
    for (VkPhysicalDeviceType type : preference)
        for (std::size_t i = 0; i < devices.size(); ++i)
            if (devices[i].usable && devices[i].type == type) return i;
    if (devices.empty())
        throw NoDeviceError("no Vulkan device found (is a driver installed? Debian: mesa-vulkan-drivers)");
    throw NoDeviceError("no Vulkan 1.3 device with a graphics queue (devices: " + namesOf(devices) + ")");
}

Device::Device(const Instance& instance, const DeviceOptions& options) {
    const auto devices = listDevices(instance.get());
    const DeviceCandidate& chosen = devices[chooseDevice(devices, options.nameFilter)];
    physical_ = chosen.handle;
    const std::optional<uint32_t> family = graphicsQueueFamily(physical_, options.presentSurface);
    if (!family) throw NoDeviceError(chosen.name + " cannot present to this window");
    queueFamily_ = *family;
    vkGetPhysicalDeviceProperties(physical_, &properties_);
    vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queue.queueFamilyIndex = queueFamily_;
    queue.queueCount = 1;
    queue.pQueuePriorities = &priority;

    VkPhysicalDeviceVulkan13Features supported13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 supported{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &supported13};
    vkGetPhysicalDeviceFeatures2(physical_, &supported);
    VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    features13.dynamicRendering = VK_TRUE;
    features13.synchronization2 = VK_TRUE;
    // Lets a custom fragment shader leave some of the vertex shader's outputs unread.
    features13.maintenance4 = supported13.maintenance4;

    // The probe's fragment shader writes the terms of its pixel to a storage buffer
    // (render/instrument_pipelines.h); lavapipe and desktop drivers offer it.
    VkPhysicalDeviceFeatures features{};
    features.fragmentStoresAndAtomics = supported.features.fragmentStoresAndAtomics;

    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.pNext = &features13;
    info.pEnabledFeatures = &features;
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queue;
    info.enabledExtensionCount = static_cast<uint32_t>(options.extensions.size());
    info.ppEnabledExtensionNames = options.extensions.data();
    VK_CHECK(vkCreateDevice(physical_, &info, nullptr, &device_));
    vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
}

Device::~Device() {
    vkDestroyDevice(device_, nullptr);
}

uint32_t Device::memoryType(uint32_t typeBits, VkMemoryPropertyFlags flags) const {
    for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
        if ((typeBits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & flags) == flags) return i;
    throw std::runtime_error("no Vulkan memory type with the required properties");
}

void Device::waitIdle() const {
    VK_CHECK(vkDeviceWaitIdle(device_));
}

}  // namespace vkphong::gpu
