// GLSL to SPIR-V with libglslang, with the flags the build's glslangValidator step
// uses (cmake/Shaders.cmake): Vulkan 1.3, SPIR-V 1.6, #include resolved against the
// including file's folder, then the include directories. Serves custom shaders
// (--vert/--frag), `shader check` and hot reload alike.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace vkphong::gpu {

enum class ShaderStage { Vertex, Fragment };

struct CompileResult {
    std::vector<uint32_t> spirv;                      // empty on failure
    std::vector<std::string> errors;                  // "file:line: message"
    std::vector<std::filesystem::path> dependencies;  // the source and every file it included
    bool ok() const { return errors.empty(); }
};

// A shader that did not compile (bad input: exit status 2). what() holds every
// "file:line: message", one per line.
class ShaderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The project's shaders/ folder: $VKPHONG_SHADER_DIR if set, else the source tree's.
std::filesystem::path builtinShaderDir();

// Stage from the extension: .vert or .frag; throws ShaderError otherwise.
ShaderStage stageOf(const std::filesystem::path& file);

CompileResult compileGlsl(std::string_view source, const std::filesystem::path& name, ShaderStage stage,
                          const std::vector<std::filesystem::path>& includeDirs);

// Reads and compiles `file`; includes search its folder, then builtinShaderDir().
CompileResult compileGlslFile(const std::filesystem::path& file);

// compileGlslFile, throwing ShaderError with all errors if it fails.
std::vector<uint32_t> compileGlslFileOrThrow(const std::filesystem::path& file);

}  // namespace vkphong::gpu
