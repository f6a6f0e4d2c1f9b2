#include "info.h"

#include "common_options.h"
#include "png_info.h"

#include "capture/errors.h"

#include "gpu/device_survey.h"

#include <cstdio>
#include <string>

using namespace vkphong::capture;

namespace vkphong::app {

int runInfo(const std::string& deviceFilter) {
    const gpu::DeviceSurvey survey = gpu::surveyDevices();
    std::printf("devices:\n");
    for (std::size_t i = 0; i < survey.devices.size(); ++i) {
        const gpu::DeviceCandidate& d = survey.devices[i];
        std::printf("  [%zu] %s (%s, Vulkan %s)%s\n", i, d.name.c_str(), gpu::deviceTypeName(d.type),
                    survey.versions[i].c_str(), d.usable ? "" : " - unusable: needs Vulkan 1.3");
    }
    // After the listing, so a filter that matches none still shows what there is.
    const std::size_t chosen = gpu::chooseDevice(survey.devices, deviceFilter);
    std::printf("chosen: [%zu] %s\n", chosen, survey.devices[chosen].name.c_str());
    std::printf("limits:\n");
    for (const auto& [name, value] : survey.limits[chosen]) std::printf("  %-31s%s\n", name.c_str(), value.c_str());
    std::printf("validation layer: %s\n", survey.validation ? "on" : "off (--validate or VKPHONG_VALIDATION=1)");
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
