// A shader module from SPIR-V words (built-in arrays or the runtime compiler).
#pragma once

#include "gpu/handle.h"

#include <cstdint>
#include <span>

namespace vkphong::gpu {

UniqueShaderModule makeShaderModule(VkDevice device, std::span<const uint32_t> spirv);

}  // namespace vkphong::gpu
