// `vkphong capture`: its options, parsed into the capture library's request
// (capture/capture.h); one frame, or a batch with --frames, --sweep or --params.
#pragma once

#include "capture/capture.h"

#include <CLI/CLI.hpp>

#include <filesystem>

namespace vkphong::app {

// The subcommand, with --confine into `confine`.
CLI::App* addCaptureCommand(CLI::App& app, capture::CaptureOptions& capture, std::filesystem::path& confine);

// Refuses options given together that do not go together, then captures.
int runCaptureCommand(const capture::CaptureOptions& capture);

}  // namespace vkphong::app
