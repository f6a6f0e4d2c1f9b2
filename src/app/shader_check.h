// `vkphong shader check FILE...`: compile each shader and check its interface against
// the host; exit 0, or 2 with "file:line: message" errors (for editors and CI).
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>
#include <vector>

namespace vkphong::app {

// `shader check`, with --confine into `confine`; returned to tell whether it was chosen.
CLI::App* addShaderCommand(CLI::App& app, std::vector<std::filesystem::path>& files, std::filesystem::path& confine);

int runShaderCheck(const std::vector<std::filesystem::path>& files);

}  // namespace vkphong::app
