#include "shader_check.h"

#include "common_options.h"

#include "capture/errors.h"

#include "glsl/glsl_compiler.h"
#include "render/shader_files.h"

#include <cstdio>
#include <map>
#include <optional>

using namespace vkphong::capture;

namespace vkphong::app {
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
        checked.result = render::compileShaderFile(file);
        checked.stage = glsl::stageOf(file);
    } catch (const glsl::ShaderError& e) {  // an unknown extension: one error, keep checking the rest
        if (checked.result.ok()) checked.result.errors.push_back(e.what());
    }
    return checked;
}

}  // namespace

// A .frag is checked against the vertex shader it would run with: the .vert of the same
// name in the same command (foo.vert with foo.frag), else the built-in phong.vert, which
// is what `capture --frag` alone pairs it with.
int runShaderCheck(const std::vector<fs::path>& files) {
    std::vector<Checked> checked;
    std::map<fs::path, const Checked*> vertices;  // by path without extension
    for (const fs::path& file : files) checked.push_back(check(file));
    for (const Checked& c : checked)
        if (c.stage == glsl::ShaderStage::Vertex) vertices.emplace(fs::path(c.file).replace_extension(), &c);

    std::optional<Checked> builtinVertex;
    int status = kExitOk;
    auto print = [&](const std::vector<std::string>& errors) {
        for (const std::string& error : errors) std::fprintf(stderr, "%s\n", error.c_str());
        if (!errors.empty()) status = kExitBadInput;
    };
    for (const Checked& c : checked) {
        print(c.result.errors);
        if (!c.result.ok() || c.stage != glsl::ShaderStage::Fragment) continue;
        const Checked* vertex = nullptr;
        if (auto paired = vertices.find(fs::path(c.file).replace_extension()); paired != vertices.end()) {
            vertex = paired->second;
        } else {
            if (!builtinVertex) {
                builtinVertex = check(render::shaderPaths().vertex);
                print(builtinVertex->result.errors);
            }
            vertex = &*builtinVertex;
        }
        if (!vertex->result.ok()) continue;  // its errors are printed already
        print(glsl::checkVaryings(c.file, c.result.shaderInterface, vertex->file.filename().string(),
                                 vertex->result.shaderInterface));
    }
    return status;
}

CLI::App* addShaderCommand(CLI::App& app, std::vector<std::filesystem::path>& files, std::filesystem::path& confine) {
    CLI::App* shader = app.add_subcommand("shader", "Work with GLSL shaders");
    shader->require_subcommand(1);
    CLI::App* check = shader->add_subcommand("check", "Compile shaders and check their interface against the host");
    check->add_option("files", files, "GLSL files (.vert, .frag)")->required();
    addConfineOption(*check, confine);
    return check;
}

}  // namespace vkphong::app
