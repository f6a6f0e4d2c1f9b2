#include "shader_check.h"

#include "errors.h"

#include "gpu/glsl_compiler.h"

#include <cstdio>

namespace vkphong::app {

int runShaderCheck(const std::vector<std::filesystem::path>& files) {
    int status = kExitOk;
    for (const auto& file : files) {
        const gpu::CompileResult result = gpu::compileGlslFile(file);
        for (const std::string& error : result.errors) std::fprintf(stderr, "%s\n", error.c_str());
        if (!result.ok()) status = kExitBadInput;
    }
    return status;
}

}  // namespace vkphong::app
