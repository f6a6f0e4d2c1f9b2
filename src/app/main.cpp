// vkphong: the command line (docs/cli.md). Each subcommand's options and work live in its own
// file; this file only makes the subcommands, parses and dispatches.
#include "capture_command.h"
#include "cli_checks.h"
#include "compare_command.h"
#include "confine_option.h"
#include "info.h"
#include "inspect_command.h"
#include "option_names.h"
#include "probe_command.h"
#include "shader_check.h"
#include "view.h"

#include "capture/errors.h"
#include "capture/version.h"

#include <CLI/CLI.hpp>

#include <cstdio>

using namespace vkphong::app;
using namespace vkphong::capture;

int main(int argc, char** argv) {
    nameOptionsInMessages();
    CLI::App app{"vkphong: hierarchical modelling and Phong shading on Vulkan"};
    app.require_subcommand(1);
    app.set_version_flag("--version", kVersion);
    app.option_defaults()->always_capture_default();  // --help shows 1280, diffuse, 1 sample

    std::filesystem::path confine;  // --confine DIR, on each command
    CaptureOptions capture;
    capture.commandLine.assign(argv, argv + argc);
    ViewOptions view;
    view.commandLine.assign(argv, argv + argc);
    std::vector<std::filesystem::path> shaderFiles;
    InfoOptions info;
    CompareOptions compare;
    InspectOptions inspect;
    ProbeCommandOptions probe;
    // In the order --help and an unknown subcommand's message list them.
    CLI::App* captureCmd = addCaptureCommand(app, capture, confine);
    CLI::App* viewCmd = addViewCommand(app, view, confine);
    CLI::App* checkCmd = addShaderCommand(app, shaderFiles, confine);
    addInfoCommand(app, info, confine);
    CLI::App* compareCmd = addCompareCommand(app, compare, confine);
    CLI::App* inspectCmd = addInspectCommand(app, inspect, confine);
    CLI::App* probeCmd = addProbeCommand(app, probe, confine);

    if (const auto unknown = unknownSubcommand(app, std::vector<std::string>(argv + 1, argv + argc))) {
        std::fprintf(stderr, "vkphong: error: %s\n", unknown->c_str());
        return kExitBadInput;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {
        return app.exit(e);  // --help, --version
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "vkphong: error: %s (see vkphong --help)\n", e.what());
        return kExitBadInput;
    }

    return runReportingErrors([&] {
        confineInputsAsAsked(confine);
        if (*captureCmd) return runCaptureCommand(capture);
        if (*viewCmd) return runView(view);
        if (*checkCmd) return runShaderCheck(shaderFiles);
        if (*compareCmd) return runCompare(compare);
        if (*inspectCmd) return runInspect(inspect);
        if (*probeCmd) return runProbeCommand(probe);
        return runInfo(info);
    });
}
