#include "compile_shader.h"

#include "glsl/glsl_compiler.h"
#include "render/shader_files.h"

#include <string>
#include <utility>

namespace vkphong::test {

std::vector<uint32_t> compileGlslFileOrThrow(const std::filesystem::path& file) {
    glsl::CompileResult result = render::compileShaderFile(file);
    if (result.ok()) return std::move(result.spirv);
    std::string message;
    for (const std::string& error : result.errors) message += (message.empty() ? "" : "\n") + error;
    throw glsl::ShaderError(message);
}

}  // namespace vkphong::test
