// A test's temporary folder to write shaders into and compile them as the renderer does
// (render::compileShaderFile: glslang, then the check against the host's interface).
#pragma once

#include "gpu_environment.h"

#include "glsl/glsl_compiler.h"
#include "render/shader_files.h"

#include <filesystem>
#include <fstream>
#include <string>

namespace vkphong::test {

class ShaderTestDir : public TempDirTest {
protected:
    std::filesystem::path write(const std::string& name, const std::string& text) const {
        std::ofstream(dir / name) << text;
        return dir / name;
    }
    glsl::CompileResult compile(const std::string& name, const std::string& text) const {
        return render::compileShaderFile(write(name, text));
    }
};

}  // namespace vkphong::test
