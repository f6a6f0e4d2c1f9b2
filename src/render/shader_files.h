// The shaders a renderer runs, as GLSL files: compiled with libglslang and checked
// against the host interface, then swapped in only if both stages pass. On failure
// the renderer keeps its last good pipeline and the errors are returned.
#pragma once

#include "renderer.h"

#include "gpu/glsl_compiler.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace vkphong::render {

// gpu::compileGlslFile checked against this renderer's interface (hostInterface()).
gpu::CompileResult compileShaderFile(const std::filesystem::path& file);

class ShaderFiles {
public:
    ShaderFiles(std::filesystem::path vertex, std::filesystem::path fragment);

    // Compiles and checks both files, and the fragment shader's inputs against the vertex
    // shader's outputs. Returns the SPIR-V, or the errors ("file:line: message" lines).
    struct Compiled {
        ShaderCode code;
        std::string errors;  // empty when both passed
    };
    Compiled compile();

    // Compiles both files and, if they pass, waits for the device and swaps them into
    // `renderer`. Returns the errors ("file:line: message" lines) when it did not.
    std::optional<std::string> reloadInto(Renderer& renderer, const gpu::Device& device);

    // What to watch: every file the last compile read, sources and includes, whether it
    // succeeded or failed, and the places an include that was not found was looked for.
    const std::vector<std::filesystem::path>& dependencies() const { return dependencies_; }

private:
    std::filesystem::path vertex_, fragment_;
    std::vector<std::filesystem::path> dependencies_;
};

}  // namespace vkphong::render
