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

// Set 3 is bound only for the post pass: a scene's shader or one with no scene that reads
// it would sample nothing.
void refusePostInputs(const std::filesystem::path& file, const glsl::ShaderInterface& shader,
                      std::vector<std::string>& errors) {
    for (const glsl::Descriptor& d : shader.descriptors)
        if (d.set == kPostSet)
            errors.push_back(file.string() + ": " + d.name + " (set 3 binding " + std::to_string(d.binding) +
                             ") is the post pass's input: only a --post shader, run after a scene, reads it");
}

}  // namespace

ShaderPaths shaderPaths(const std::filesystem::path& vert, const std::filesystem::path& frag) {
    const std::filesystem::path builtin = glsl::builtinShaderDir();
    return {vert.empty() ? builtin / "phong.vert" : vert, frag.empty() ? builtin / "phong.frag" : frag,
            !vert.empty() || !frag.empty()};
}

ShaderPaths screenShaderPaths(const std::filesystem::path& frag, bool post) {
    return {glsl::builtinShaderDir() / "screen.vert", frag, true, post};
}

glsl::CompileResult compileShaderFile(const std::filesystem::path& file) {
    return glsl::compileGlslFile(file, hostInterface());
}

ShaderFiles::ShaderFiles(std::filesystem::path vertex, std::filesystem::path fragment, bool postInputs)
    : vertex_(std::move(vertex)), fragment_(std::move(fragment)), postInputs_(postInputs),
      dependencies_{vertex_, fragment_} {}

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
    if (errors.empty() && !postInputs_) {
        refusePostInputs(vertex_, vertex.shaderInterface, errors);
        refusePostInputs(fragment_, fragment.shaderInterface, errors);
    }
    glsl::UserInputs user = fragment.userInputs;
    if (errors.empty()) errors = glsl::mergeUserInputs(user, vertex.userInputs, vertex_.string());
    if (!errors.empty()) return {{}, glsl::errorLines(errors), {}};
    std::vector<uint32_t> inputs;
    for (const glsl::StageVariable& v : vertex.shaderInterface.inputs) inputs.push_back(v.location);
    return {{vertex.spirv, fragment.spirv, std::move(inputs)}, {}, std::move(user)};
}

}  // namespace vkphong::render
