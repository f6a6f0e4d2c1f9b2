// `vkphong view`: the scene in a window, with an orbit camera, joint sliders, the
// shading iterations, and reload of the scene file when it changes on disk.
#pragma once

#include "capture/render_options.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace vkphong::app {

struct ViewOptions {
    capture::RenderOptions render;
    int frames = 0;                      // quit after this many presented frames (0: run until closed)
    std::filesystem::path screenshot;    // write the last presented frame here
    bool noUi = false;                   // start with the panel hidden
    bool noVsync = false;                // MAILBOX or IMMEDIATE instead of FIFO
    bool bench = false;                  // print median and p99 frame time at exit
    std::vector<std::string> resizes;    // test hook: WxH sizes applied one every 10 frames
    int reportEvery = 0;                 // bench hook: frame count and resident memory every N frames
    bool noMetadata = false;             // screenshots without provenance tEXt chunks
    std::vector<std::string> commandLine;  // argv, for vkphong.command
    std::string view = "color";          // --view color|depth|ids: the image at the start
    std::optional<std::size_t> draws;    // --draws K: draw stepping's first K draws at the start
    std::string probe;                   // --probe X,Y: probe that pixel once the first frame is up
    std::string select;                  // --select PATH: the scene tree's node of that path selected
};

// The subcommand, with --confine into `confine`.
CLI::App* addViewCommand(CLI::App& app, ViewOptions& view, std::filesystem::path& confine);

int runView(const ViewOptions& options);

}  // namespace vkphong::app
