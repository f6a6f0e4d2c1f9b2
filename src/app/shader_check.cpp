#include "shader_check.h"

#include "common_options.h"

#include "capture/errors.h"

#include "render/shader_check.h"

#include <cstdio>

using namespace vkphong::capture;

namespace vkphong::app {

int runShaderCheck(const std::vector<std::filesystem::path>& files) {
    const std::vector<std::string> errors = render::checkShaderFiles(files);
    for (const std::string& error : errors) std::fprintf(stderr, "%s\n", error.c_str());
    return errors.empty() ? kExitOk : kExitBadInput;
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
