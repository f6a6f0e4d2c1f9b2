// The shaders a renderer runs, as GLSL files: both stages compiled with libglslang and
// checked against the host interface and each other, giving SPIR-V or the errors. The
// caller swaps good code in (Renderer::setShaders), so a failure keeps the last good
// pipeline; and it lists every file read, for hot reload to watch.
#pragma once

#include "render/renderer.h"

#include "glsl/glsl_compiler.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace vkphong::render {

// The GLSL files a command runs: --vert/--frag where given, else the built-in
// phong.vert/phong.frag in the shader folder (glsl::builtinShaderDir()). The one place
// that decides it, for capture, the viewer and `shader check`.
struct ShaderPaths {
    std::filesystem::path vertex, fragment;
    bool custom = false;      // either stage was given
    bool postInputs = false;  // a --post pass: it may read postColor and postDepth (set 3)
};
ShaderPaths shaderPaths(const std::filesystem::path& vert = {}, const std::filesystem::path& frag = {});

// The pair of a full-screen fragment shader (--post, or --frag with no scene): the
// built-in screen.vert in the shader folder, which gives it no varyings, and `frag`;
// `post`: it runs after a scene and may read the lit image and its depth.
ShaderPaths screenShaderPaths(const std::filesystem::path& frag, bool post);

// glsl::compileGlslFile checked against this renderer's interface (hostInterface()).
glsl::CompileResult compileShaderFile(const std::filesystem::path& file);

class ShaderFiles {
public:
    ShaderFiles(std::filesystem::path vertex, std::filesystem::path fragment, bool postInputs = false);
    explicit ShaderFiles(const ShaderPaths& paths) : ShaderFiles(paths.vertex, paths.fragment, paths.postInputs) {}

    // Compiles and checks both files, and the fragment shader's inputs against the vertex
    // shader's outputs. Returns the SPIR-V, or the errors ("file:line: message" lines).
    struct Compiled {
        ShaderCode code;
        std::string errors;  // empty when both passed
        // What the pair lets its user set (set 2): the fragment shader's, with the vertex
        // shader's members and samplers; the mode reads are the fragment shader's.
        glsl::UserInputs user;
    };
    Compiled compile();

    // What to watch: every file the last compile read, sources and includes, whether it
    // succeeded or failed, and the places an include that was not found was looked for.
    const std::vector<std::filesystem::path>& dependencies() const { return dependencies_; }

private:
    std::filesystem::path vertex_, fragment_;
    bool postInputs_ = false;
    std::vector<std::filesystem::path> dependencies_;
};

}  // namespace vkphong::render
