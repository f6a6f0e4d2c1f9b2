#include "render/shader_check.h"

#include "render/shader_files.h"

#include "glsl/glsl_compiler.h"
#include "glsl/shader_interface.h"

#include <map>
#include <optional>

namespace vkphong::render {
namespace fs = std::filesystem;
namespace {

struct Checked {
    fs::path file;
    std::optional<glsl::ShaderStage> stage;  // none: not a .vert or .frag
    glsl::CompileResult result;
};

Checked check(const fs::path& file) {
    Checked checked{file, std::nullopt, {}};
    try {
        // Compiled first: it checks the file before its extension, so /dev/zero is "not a
        // regular file" (one error, not two).
        checked.result = compileShaderFile(file);
        checked.stage = glsl::stageOf(file);
    } catch (const glsl::ShaderError& e) {  // an unknown extension: one error, keep checking the rest
        if (checked.result.ok()) checked.result.errors.push_back(e.what());
    }
    return checked;
}

void append(std::vector<std::string>& errors, const std::vector<std::string>& more) {
    errors.insert(errors.end(), more.begin(), more.end());
}

}  // namespace

std::vector<std::string> checkShaderFiles(const std::vector<fs::path>& files) {
    std::vector<Checked> checked;
    std::map<fs::path, const Checked*> vertices;  // by path without extension
    for (const fs::path& file : files) checked.push_back(check(file));
    for (const Checked& c : checked)
        if (c.stage == glsl::ShaderStage::Vertex) vertices.emplace(fs::path(c.file).replace_extension(), &c);

    std::optional<Checked> builtinVertex;
    std::vector<std::string> errors;
    for (const Checked& c : checked) {
        append(errors, c.result.errors);
        if (!c.result.ok() || c.stage != glsl::ShaderStage::Fragment) continue;
        const Checked* vertex = nullptr;
        if (auto paired = vertices.find(fs::path(c.file).replace_extension()); paired != vertices.end()) {
            vertex = paired->second;
        } else {
            if (!builtinVertex) {
                builtinVertex = check(shaderPaths().vertex);
                append(errors, builtinVertex->result.errors);
            }
            vertex = &*builtinVertex;
        }
        if (!vertex->result.ok()) continue;  // its errors are listed already
        append(errors, glsl::checkVaryings(c.file, c.result.shaderInterface, vertex->file.filename().string(),
                                          vertex->result.shaderInterface));
    }
    return errors;
}

}  // namespace vkphong::render
