// `vkphong info`: the Vulkan devices seen, the one chosen, the limits that matter.
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>

namespace vkphong::app {

struct InfoOptions {
    std::string device;          // --device
    std::filesystem::path file;  // a PNG: its metadata instead of the devices
};

void addInfoCommand(CLI::App& app, InfoOptions& info, std::filesystem::path& confine);

int runInfo(const std::string& deviceFilter);
// The devices, or with a file the PNG's metadata (png_info.h).
int runInfo(const InfoOptions& info);

}  // namespace vkphong::app
