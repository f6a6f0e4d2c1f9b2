#include "gpu/shader.h"

#include "gpu/check.h"

namespace vkphong::gpu {

UniqueShaderModule makeShaderModule(VkDevice device, std::span<const uint32_t> spirv) {
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = spirv.size_bytes();
    info.pCode = spirv.data();
    VkShaderModule module;
    VK_CHECK(vkCreateShaderModule(device, &info, nullptr, &module));
    return UniqueShaderModule(device, module);
}

}  // namespace vkphong::gpu
