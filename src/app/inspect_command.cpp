#include "inspect_command.h"

#include "cli_checks.h"
#include "common_options.h"

#include <map>

using namespace vkphong::capture;

namespace vkphong::app {

CLI::App* addInspectCommand(CLI::App& app, InspectOptions& inspect, std::filesystem::path& confine) {
    CLI::App* cmd = app.add_subcommand(
        "inspect", "The traversal without rendering: push, each operation, draw, pop (text, json or OpenGL 1.x C)");
    RenderOptions& o = inspect.render;
    cmd->add_option("scene", o.scene, "Scene file (vkphong-scene/1 JSON) or model")->required()->check(CLI::ExistingFile);
    cmd->add_option("--set", o.assignments, "Override a scene parameter: NAME=VALUE (clamped to min/max)")
        ->allow_extra_args(false)
        ->default_str("");
    cmd->add_option("--time", o.time, "Animation time in seconds: tracked parameters take their values there, before --set")
        ->check(CLI::Number)
        ->default_str("0");
    cmd->add_option("--animation", o.animation, "Play glTF animation N of the model in place of the one it plays")
        ->type_name("N");
    const std::map<std::string, InspectFormat> formats{
        {"text", InspectFormat::Text}, {"json", InspectFormat::Json}, {"gl", InspectFormat::Gl}};
    cmd->add_option_function<std::string>(
           "--format", [&inspect, formats](const std::string& word) { inspect.format = formats.at(word); },
           "text (an indented trace), json (the draws' matrices), gl (OpenGL 1.x C code)")
        ->check(CLI::Validator(
            [formats](std::string& word) -> std::string {
                return formats.count(word) ? "" : word + ": unknown format (formats: text, json, gl)";
            },
            "FORMAT"))
        ->default_str("text");
    addConfineOption(*cmd, confine);
    return cmd;
}

}  // namespace vkphong::app
