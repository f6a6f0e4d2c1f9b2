// `vkphong capture`: render one frame of a scene headlessly and write a PNG, with its
// provenance as tEXt chunks, and optionally compare it with a reference (--ref).
#pragma once

#include "reference_check.h"
#include "render_options.h"

#include <filesystem>
#include <string>
#include <vector>

namespace vkphong::app {

struct CaptureOptions {
    RenderOptions render;
    std::filesystem::path output;
    bool timings = false;
    bool noMetadata = false;               // --no-metadata: no tEXt chunks
    ReferenceOptions reference;            // --ref, --tolerance, --max-fraction
    std::vector<std::string> commandLine;  // argv, for vkphong.command
};

int runCapture(const CaptureOptions& options);

}  // namespace vkphong::app
