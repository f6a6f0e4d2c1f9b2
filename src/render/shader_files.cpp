#include "render/shader_files.h"

#include "shader_interface_table.h"

#include "glsl/shader_interface.h"
#include "glsl/user_values.h"

#include <algorithm>

namespace vkphong::render {
namespace {

void addUnique(std::vector<std::filesystem::path>& to, const std::vector<std::filesystem::path>& from) {
    for (const auto& f : from)
        if (std::find(to.begin(), to.end(), f) == to.end()) to.push_back(f);
}

std::string joined(const std::vector<std::string>& lines) {
    std::string text;
    for (const std::string& line : lines) text += (text.empty() ? "" : "\n") + line;
    return text;
}

}  // namespace

ShaderPaths shaderPaths(const std::filesystem::path& vert, const std::filesystem::path& frag) {
    const std::filesystem::path builtin = glsl::builtinShaderDir();
    return {vert.empty() ? builtin / "phong.vert" : vert, frag.empty() ? builtin / "phong.frag" : frag,
            !vert.empty() || !frag.empty()};
}

ShaderPaths screenShaderPaths(const std::filesystem::path& frag) {
    return {glsl::builtinShaderDir() / "screen.vert", frag, true};
}

glsl::CompileResult compileShaderFile(const std::filesystem::path& file) {
    return glsl::compileGlslFile(file, hostInterface());
}

ShaderFiles::ShaderFiles(std::filesystem::path vertex, std::filesystem::path fragment)
    : vertex_(std::move(vertex)), fragment_(std::move(fragment)), dependencies_{vertex_, fragment_} {}

ShaderFiles::Compiled ShaderFiles::compile() {
    const glsl::CompileResult vertex = compileShaderFile(vertex_);
    const glsl::CompileResult fragment = compileShaderFile(fragment_);
    // What this compile read or looked for, even when it failed: fixing or creating an
    // include must trigger a reload, and one no longer included need not. Each result
    // lists its source first, even one that could not be read.
    dependencies_.clear();
    addUnique(dependencies_, vertex.dependencies);
    addUnique(dependencies_, fragment.dependencies);
    std::vector<std::string> errors = vertex.errors;
    errors.insert(errors.end(), fragment.errors.begin(), fragment.errors.end());
    if (errors.empty()) {
        errors = glsl::checkVaryings(fragment_, fragment.shaderInterface, vertex_.filename().string(),
                                    vertex.shaderInterface);
    }
    glsl::UserInputs user = fragment.userInputs;
    if (errors.empty()) errors = glsl::mergeUserInputs(user, vertex.userInputs, vertex_.string());
    if (!errors.empty()) return {{}, joined(errors), {}};
    std::vector<uint32_t> inputs;
    for (const glsl::StageVariable& v : vertex.shaderInterface.inputs) inputs.push_back(v.location);
    return {{vertex.spirv, fragment.spirv, std::move(inputs)}, {}, std::move(user)};
}

}  // namespace vkphong::render
