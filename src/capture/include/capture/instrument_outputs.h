// capture --output-depth and --output-ids (docs/cli.md, "Depth and ID images"): the
// renderer's instrument image (per pixel the covering draw's index + 1 and its eye depth)
// turned into two 16-bit grey PNGs and the ID image's legend, for one capture or each
// frame of a batch.
#pragma once

#include "capture/render_options.h"

#include "image/png_file.h"
#include "io/output_file.h"
#include "scene/scene.h"
#include "scene/traverse.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace vkphong::capture {

// The files asked for; empty: not asked. In a batch each is a pattern like --output.
struct InstrumentFiles {
    std::filesystem::path depth, ids;
    bool requested() const { return !depth.empty() || !ids.empty(); }
};

// The ID image's legend: `ids` with its extension replaced by .json ("i_07.png" ->
// "i_07.json", "ids" -> "ids.json").
std::filesystem::path legendPath(const std::filesystem::path& ids);

// UsageError naming the option: "-" (a PNG and its legend cannot share standard output),
// or with --vert or --frag (the instruments draw with the built-in shaders).
void checkInstrumentRequest(const InstrumentFiles& files, const RenderOptions& options);

// Where one capture (or one batch frame) writes, each checked as --output is; the legend
// beside the ID image.
struct InstrumentOutputs {
    std::optional<io::OutputFile> depth, ids, legend;
};
InstrumentOutputs checkedInstrumentOutputs(const std::filesystem::path& depth, const std::filesystem::path& ids,
                                           const RenderOptions& options);

// UsageError when two of the files are one (-o and --output-depth, the legend and -o, ...):
// one would overwrite the other. `output`: -o's file (the frame's, in a batch).
void refuseSharedFiles(const io::OutputFile& output, const InstrumentOutputs& outputs);

// UsageError when the ID image's 16 bits cannot hold index + 1 of every draw.
void checkIdCapacity(std::size_t draws);

// The depth a 16-bit sample's 0 and 65535 stand for: the camera's near and far, or where
// far is not finite the largest depth drawn (near + 1 when nothing is drawn).
struct DepthRange {
    float near = 0.0f, far = 1.0f;
};
DepthRange depthRange(float near, float far, std::span<const glm::uvec2> instruments);

// Per pixel round(65535 (z - near) / (far - near)) clamped to 0..65535; background 65535.
std::vector<uint16_t> depthSamples(std::span<const glm::uvec2> instruments, DepthRange range);
// Per pixel the covering draw's index + 1; background 0.
std::vector<uint16_t> idSamples(std::span<const glm::uvec2> instruments);

// {"background": 0, "ids": [{"index": 1, "draw": 0, "node": ..., "geometry": 0,
// "mesh": ..., "material": ...}, ...]}: one entry per draw, index = draw + 1.
std::string idLegendJson(const scene::Scene& scene, const std::vector<std::string>& nodePaths,
                         const scene::DrawList& draws);

// One frame's instruments, read back, with what their files carry.
struct InstrumentFrame {
    uint32_t width = 0, height = 0;
    std::vector<glm::uvec2> pixels;  // Capture::readbackInstruments' layout
    float near = 0.0f, far = 1.0f;   // the frame's camera
    std::string legend;              // idLegendJson
    std::vector<image::PngText> text;  // the usual metadata (none with --no-metadata)
};

// The sha256 of each file written ("" for one not asked for).
struct WrittenInstruments {
    std::string depthSha256, idsSha256, legendSha256;
};

// Encodes and writes the images (and the legend) `outputs` has, each atomically.
WrittenInstruments writeInstruments(const InstrumentOutputs& outputs, const InstrumentFrame& frame);

}  // namespace vkphong::capture
