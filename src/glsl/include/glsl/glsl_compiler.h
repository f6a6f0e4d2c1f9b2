// GLSL to SPIR-V with libglslang, with the flags the build's glslangValidator step
// uses, both defined once in cmake/Shaders.cmake (Vulkan 1.3, SPIR-V 1.6, shaders/ as
// the include directory); #include resolves against the including file's folder
// first. Serves custom shaders (--vert/--frag), `shader check` and hot reload alike;
// compileGlslFile also checks the shader's interface against the host's, which it is
// given as data (shader_interface.h).
#pragma once

#include "glsl/shader_interface.h"
#include "glsl/user_inputs.h"

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace vkphong::glsl {

struct CompileResult {
    std::vector<uint32_t> spirv;                      // empty on failure
    std::vector<std::string> errors;                  // "file:line: message" or "file: message"; the real one first
    // What to watch: the source and every file it included or tried to, even when that
    // failed (a refused include; one not found, at each place it was looked for).
    std::vector<std::filesystem::path> dependencies;
    ShaderInterface shaderInterface;                  // what the shader uses, once it compiled
    UserInputs userInputs;                            // its Params members, textures, mode reads, once it compiled
    bool ok() const { return errors.empty(); }
};

// A shader that did not compile or does not fit the host (bad input: exit status 2).
// what() holds every error, one per line.
class ShaderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Errors as ShaderError::what() and the viewer's panel show them: one per line.
std::string errorLines(const std::vector<std::string>& errors);

// The project's shaders/ folder: $VKPHONG_SHADER_DIR if set, else the source tree's.
std::filesystem::path builtinShaderDir();

// Stage from the extension: .vert or .frag; throws ShaderError otherwise.
ShaderStage stageOf(const std::filesystem::path& file);

// Reads and compiles `file`; includes search its folder, then builtinShaderDir(). The
// file and every include must be a regular file within io::inputSizeLimit(), and
// includes nest at most 32 deep (a cycle says "include recursion: a -> b -> a"). A
// shader that compiles is then checked against `host` (checkInterface) and its user
// inputs read (user_inputs.h: a bad Params member or comment is an error): any mismatch
// is an error too, and leaves spirv empty. Throws io::InputFileError only for a
// malformed VKPHONG_MAX_INPUT_BYTES, which no file can fix.
CompileResult compileGlslFile(const std::filesystem::path& file, const ShaderInterface& host);

}  // namespace vkphong::glsl
