// `vkphong shader check FILE...`: compile each shader and check its interface against
// the host; exit 0, or 2 with "file:line: message" errors (for editors and CI).
#pragma once

#include <filesystem>
#include <vector>

namespace vkphong::app {

int runShaderCheck(const std::vector<std::filesystem::path>& files);

}  // namespace vkphong::app
