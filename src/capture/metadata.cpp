#include "capture/metadata.h"

#include "capture/version.h"

#include "capture/batch/manifest.h"


#include <charconv>

namespace vkphong::capture {
namespace {

std::string shortestFloat(float value) {
    char text[32];
    const auto [end, error] = std::to_chars(text, text + sizeof text, value);
    return error == std::errc() ? std::string(text, end) : std::to_string(value);
}

bool plainShellWord(const std::string& word) {
    if (word.empty()) return false;
    for (const char c : word) {
        const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                           std::string_view("@%+=:,./_-").find(c) != std::string_view::npos;
        if (!plain) return false;
    }
    return true;
}

}  // namespace

std::string parametersJson(const std::vector<scene::Parameter>& parameters) {
    std::vector<std::pair<std::string, float>> values;
    for (const scene::Parameter& parameter : parameters) values.emplace_back(parameter.name, parameter.value);
    return batch::parametersJson(values);  // the manifest's form
}

std::string shadingJson(const render::ShadingOptions& shading, scene::ColorEncoding color) {
    std::string json = "{\"mode\":\"";
    json.append(render::shadingModeName(shading.mode)).append("\",\"interpolation\":\"");
    json.append(render::interpolationName(shading.interpolation)).append("\",\"term\":\"");
    json.append(render::termName(shading.term)).append("\",\"color\":\"");
    return json.append(scene::colorEncodingName(color)).append("\"}");
}

std::string driverDescription(VkPhysicalDevice device) {
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
    vkGetPhysicalDeviceProperties2(device, &properties);
    std::string text = driver.driverName;
    return text.append(", ").append(driver.driverInfo);
}

std::string shellQuoted(const std::vector<std::string>& words) {
    std::string line;
    for (const std::string& word : words) {
        if (!line.empty()) line.push_back(' ');
        if (plainShellWord(word)) {
            line.append(word);
            continue;
        }
        line.push_back('\'');
        for (const char c : word) c == '\'' ? line.append("'\\''") : line.append(1, c);
        line.push_back('\'');
    }
    return line;
}

std::vector<image::PngText> captureMetadata(const CaptureProvenance& provenance,
                                             const std::vector<scene::Parameter>& parameters,
                                             const render::ShadingOptions& shading, scene::ColorEncoding color,
                                             VkPhysicalDevice device) {
    VkPhysicalDeviceProperties properties;
    vkGetPhysicalDeviceProperties(device, &properties);
    return {
        {"Software", capture::kVersion},
        {"vkphong.scene-sha256", provenance.sceneSha256},
        {"vkphong.parameters", parametersJson(parameters)},
        {"vkphong.time", shortestFloat(provenance.time)},
        {"vkphong.shading", shadingJson(shading, color)},
        {"vkphong.device", properties.deviceName},
        {"vkphong.driver", driverDescription(device)},
        {"vkphong.command", shellQuoted(provenance.commandLine)},
    };
}

}  // namespace vkphong::capture
