#include "capture_command.h"

#include "cli_checks.h"
#include "common_options.h"

#include "capture/errors.h"

using namespace vkphong::capture;

namespace vkphong::app {
namespace {

// docs/cli.md, "Additions": batch; docs/batch.md. Combined as checked below, parsed by runBatchCapture.
void addBatchOptions(CLI::App& cmd, BatchOptions& b) {
    const char* group = "Batch (one process, many frames; OUTPUT then holds %d or %0Nd, or is - for raw RGBA8)";
    cmd.add_option("--frames", b.frames, "Render animation frames A..B inclusive, frame f at time f / FPS")
        ->type_name("A:B")
        ->group(group);
    // At least 0.001, so the clock of frame 2^40 (the most frames a batch has) stays finite.
    cmd.add_option("--fps", b.fps, "Frames per second of --frames (default 24)")
        ->check(numberIn(0.001, 1e6))
        ->type_name("F")
        ->group(group);
    cmd.add_option("--sweep", b.sweeps,
                   "COUNT values of a parameter from START to STOP inclusive; several: their product, the last "
                   "varying fastest")
        ->type_name("NAME=START:STOP:COUNT")
        ->allow_extra_args(false)
        ->default_str("")
        ->group(group);
    cmd.add_option("--params", b.params, "One frame per JSON line: {\"theta\": 30, \"time\": 1.5}")
        ->type_name("FILE.jsonl")
        ->group(group);
    cmd.add_option("--shard", b.shard, "Render shard I of N: frames floor(I*T/N) .. floor((I+1)*T/N)-1")
        ->type_name("I/N")
        ->group(group);
    cmd.add_option("--shard-count", b.shardCount, "Shards of a Kubernetes Indexed Job; JOB_COMPLETION_INDEX is I")
        ->check(integerIn(1, 1 << 30))
        ->type_name("N")
        ->group(group);
    cmd.add_option("--manifest", b.manifest, "Append a JSON line per finished frame (index, file, parameters, time, sha256)")
        ->type_name("FILE.jsonl")
        ->group(group);
    cmd.add_flag("--skip-existing", b.skipExisting, "Skip frames whose file is already a complete PNG")->group(group);
    cmd.add_option("--progress", b.progress, "auto (a bar on a terminal), bar, jsonl (a JSON line per frame), none")
        ->type_name("MODE")
        ->group(group);
}

// docs/cli.md, "Depth and ID images".
void addInstrumentOptions(CLI::App& cmd, InstrumentFiles& files) {
    const char* group = "Depth and ID images (16-bit grey PNGs; a batch: patterns like --output)";
    cmd.add_option("--output-depth", files.depth, "Eye depth per pixel, 0 at the camera's near plane, 65535 at far")
        ->type_name("D.png")
        ->group(group);
    cmd.add_option("--output-ids", files.ids, "The covering draw's index + 1 per pixel (0 background), legend I.json beside")
        ->type_name("I.png")
        ->group(group);
}

// Options that only a batch takes, or that a batch does not (docs/cli.md, "Additions").
void checkBatchCombinations(const CaptureOptions& options) {
    const BatchOptions& b = options.batch;
    if (!options.reference.ref.empty()) throw UsageError("--ref: not with a batch (compare each frame with vkphong compare)");
    if (!options.pixel.empty()) throw UsageError("--pixel: not with a batch (print one frame's pixel with --time)");
    if (!b.frames.empty() && options.render.time != 0.0f)
        throw UsageError("--time: not with --frames, which gives each frame its time");
    if (b.fps && b.frames.empty()) throw UsageError("--fps: only with --frames");
    if (!b.shard.empty() && b.shardCount) throw UsageError("--shard-count: not with --shard (it is for JOB_COMPLETION_INDEX)");
    if (options.output == "-" && b.skipExisting) throw UsageError("--skip-existing: not with -o - (raw frames on stdout)");
}

void checkNotBatchOptions(const BatchOptions& batch) {
    const auto refuse = [](const char* option) {
        throw UsageError(std::string(option) + ": only for a batch (--frames, --sweep or --params)");
    };
    if (batch.fps) refuse("--fps");
    if (!batch.shard.empty()) refuse("--shard");
    if (batch.shardCount) refuse("--shard-count");
    if (!batch.manifest.empty()) refuse("--manifest");
    if (batch.skipExisting) refuse("--skip-existing");
    if (batch.progress != "auto") refuse("--progress");
}

}  // namespace

int runCaptureCommand(const CaptureOptions& capture) {
    checkSceneOrShader(capture.render);
    if (capture.batch.requested()) checkBatchCombinations(capture);
    else checkNotBatchOptions(capture.batch);
    return runCapture(capture);
}

CLI::App* addCaptureCommand(CLI::App& app, CaptureOptions& capture, std::filesystem::path& confine) {
    CLI::App* cmd = app.add_subcommand("capture", "Render one frame headlessly to a PNG");
    addRenderOptions(*cmd, capture.render);
    cmd->add_option("-o,--output", capture.output, "Output PNG file (a batch: a %04d pattern, or - for raw frames)")
        ->required();
    cmd->add_flag("--timings", capture.timings, "Print phase timings to stderr (for bench/)");
    cmd->add_flag("--no-metadata", capture.noMetadata, "Write no provenance tEXt chunks (vkphong info FILE.png shows them)");
    CLI::Option* ref = cmd->add_option("--ref", capture.reference.ref,
                                       "Compare with this PNG: exit 3 on a mismatch, the difference image beside the output");
    for (CLI::Option* option : addCompareRule(*cmd, capture.reference.rule)) option->needs(ref);
    cmd->add_option("--pixel", capture.pixel,
                    "Print what the shaders' debugPrintfEXT calls print for this pixel (0,0 top left) on stderr")
        ->type_name("X,Y");
    addInstrumentOptions(*cmd, capture.instruments);
    addBatchOptions(*cmd, capture.batch);
    addConfineOption(*cmd, confine);
    return cmd;
}

}  // namespace vkphong::app
