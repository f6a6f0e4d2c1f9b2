// `vkphong probe SCENE --pixel X,Y`: capture's scene, camera and shading options and the
// pixel, parsed into capture/probe.h's request; the report printed on stdout.
#pragma once

#include "capture/probe.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>

namespace vkphong::app {

struct ProbeCommandOptions {
    capture::ProbeOptions probe;
    std::string format = "text";  // --format text|json
};

// The subcommand, with --confine into `confine`.
CLI::App* addProbeCommand(CLI::App& app, ProbeCommandOptions& probe, std::filesystem::path& confine);

// Refuses the options the probe cannot honour, probes and prints the report.
int runProbeCommand(const ProbeCommandOptions& probe);

}  // namespace vkphong::app
