// `vkphong capture`: render one frame of a scene headlessly and write a PNG, with its
// provenance as tEXt chunks, and optionally compare it with a reference (--ref).
#pragma once

#include "capture/instrument_outputs.h"
#include "capture/reference_check.h"
#include "capture/render_options.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace vkphong::capture {

// The batch options (docs/cli.md, "Additions"), as given; parsed by runBatchCapture.
struct BatchOptions {
    std::string frames;               // --frames A:B
    std::optional<float> fps;         // --fps F (24 when not given)
    std::vector<std::string> sweeps;  // --sweep NAME=START:STOP:COUNT
    std::filesystem::path params;     // --params FILE.jsonl
    std::string shard;                // --shard I/N
    std::optional<uint32_t> shardCount;  // --shard-count N, with JOB_COMPLETION_INDEX
    std::filesystem::path manifest;   // --manifest FILE.jsonl
    bool skipExisting = false;
    std::string progress = "auto";    // --progress auto|bar|jsonl|none

    // Whether the command is a batch: any of --frames, --sweep, --params.
    bool requested() const { return !frames.empty() || !sweeps.empty() || !params.empty(); }
};

struct CaptureOptions {
    RenderOptions render;
    std::filesystem::path output;
    bool timings = false;
    bool noMetadata = false;               // --no-metadata: no tEXt chunks
    ReferenceOptions reference;            // --ref, --tolerance, --max-fraction
    std::vector<std::string> commandLine;  // argv, for vkphong.command
    BatchOptions batch;
    std::string pixel;                     // --pixel X,Y: shader printf of that pixel (pixel_printf.h)
    InstrumentFiles instruments;           // --output-depth, --output-ids (instrument_outputs.h)
};

// One frame, or a batch (batch_capture.h) when options.batch asks for one.
int runCapture(const CaptureOptions& options);

}  // namespace vkphong::capture
