// `vkphong compare A.png B.png`: its options, parsed into capture/compare.h's request.
#pragma once

#include "capture/compare.h"

#include <CLI/CLI.hpp>

#include <filesystem>

namespace vkphong::app {

CLI::App* addCompareCommand(CLI::App& app, capture::CompareOptions& compare, std::filesystem::path& confine);

}  // namespace vkphong::app
