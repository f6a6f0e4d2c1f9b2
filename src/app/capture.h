// `vkphong capture`: render one frame of a scene headlessly and write a PNG.
#pragma once

#include "render_options.h"

#include <filesystem>

namespace vkphong::app {

struct CaptureOptions {
    RenderOptions render;
    std::filesystem::path output;
    bool timings = false;
};

int runCapture(const CaptureOptions& options);

}  // namespace vkphong::app
