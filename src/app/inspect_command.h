// `vkphong inspect SCENE`: its options, parsed into capture/inspect.h's request.
#pragma once

#include "capture/inspect.h"

#include <CLI/CLI.hpp>

#include <filesystem>

namespace vkphong::app {

CLI::App* addInspectCommand(CLI::App& app, capture::InspectOptions& inspect, std::filesystem::path& confine);

}  // namespace vkphong::app
