#include "probe_command.h"

#include "common_options.h"

#include "capture/errors.h"

#include <cstdio>

using namespace vkphong::capture;

namespace vkphong::app {
namespace {

// The probe's passes are the built-in shaders compiled for it (docs/cli.md, "probe").
void refuseCustomShaders(const RenderOptions& o) {
    const auto refuse = [](bool given, const char* option, const char* why) {
        if (given) throw UsageError(std::string(option) + ": not with probe, " + why);
    };
    const char* builtin = "which runs the built-in shaders only (its ID and probe passes are compiled from them, "
                          "so a custom shader's pixels would not be the terms it reports)";
    refuse(!o.vert.empty(), "--vert", builtin);
    refuse(!o.frag.empty(), "--frag", builtin);
    refuse(!o.post.empty(), "--post", "which reports the lit scene's equation, and a post pass rewrites the image");
}

}  // namespace

CLI::App* addProbeCommand(CLI::App& app, ProbeCommandOptions& probe, std::filesystem::path& confine) {
    CLI::App* cmd = app.add_subcommand(
        "probe", "Render as capture does and report one pixel: its draw, P, N and each term of the equation");
    addRenderOptions(*cmd, probe.probe.render);
    cmd->add_option("--pixel", probe.probe.pixel, "The pixel to report, 0,0 the top left")
        ->type_name("X,Y")
        ->required();
    cmd->add_option("--format", probe.format, "text (the equation line by line) or json")
        ->check(CLI::IsMember({"text", "json"}))
        ->type_name("FORMAT");
    addConfineOption(*cmd, confine);
    return cmd;
}

int runProbeCommand(const ProbeCommandOptions& probe) {
    refuseCustomShaders(probe.probe.render);
    const std::optional<ProbeReport> report = probePixel(probe.probe);
    if (!report) return kExitFailure;  // validation messages, already said
    const std::string text = probe.format == "json" ? probeJson(*report) : probeText(*report);
    std::fwrite(text.data(), 1, text.size(), stdout);
    return std::fflush(stdout) == 0 ? kExitOk : kExitFailure;
}

}  // namespace vkphong::app
