// `vkphong info`: the Vulkan devices seen, the one chosen, the limits that matter.
#pragma once

#include <string>

namespace vkphong::app {

int runInfo(const std::string& deviceFilter);

}  // namespace vkphong::app
