// vkphong: the command line (CLI.md). Each subcommand's work lives in its own file;
// this file only declares the options and dispatches.
#include "capture/capture.h"
#include "cli_checks.h"
#include "capture/compare.h"
#include "confine_option.h"
#include "capture/errors.h"
#include "info.h"
#include "png_info.h"
#include "shader_check.h"
#include "capture/version.h"
#include "view.h"

#include <CLI/CLI.hpp>

#include <cstdio>

namespace {

using namespace vkphong::app;

void addRenderOptions(CLI::App& cmd, RenderOptions& o) {
    cmd.add_option("scene", o.scene, "Scene file (vkphong-scene/1 JSON)")->required()->check(CLI::ExistingFile);
    cmd.add_option("--width", o.width, "Image width in pixels")->check(integerIn(1, 16384));
    cmd.add_option("--height", o.height, "Image height in pixels")->check(integerIn(1, 16384));
    cmd.add_option("--set", o.assignments, "Override a scene parameter: NAME=VALUE (clamped to min/max)")
        ->allow_extra_args(false)
        ->default_str("");  // shown without "=[]"
    cmd.add_option("--time", o.time, "Animation time in seconds: tracked parameters take their values there, before --set")
        ->check(CLI::Number)
        ->default_str("0");
    cmd.add_option("--shading", o.shading, "Shading mode: emissive, ambient, diffuse, phong, blinn");
    cmd.add_option("--interpolation", o.interpolation, "Where lighting is computed: flat, gouraud, phong (per fragment)");
    cmd.add_option("--term", o.term, "Show one term only: ke, ambient, diffuse, specular (default all)");
    cmd.add_option("--vert", o.vert, "Custom vertex shader (GLSL, compiled at start)")->check(CLI::ExistingFile);
    cmd.add_option("--frag", o.frag, "Custom fragment shader (GLSL, compiled at start)")->check(CLI::ExistingFile);
    cmd.add_option("--device", o.device, "Vulkan device: an index or whole words of a name, as `vkphong info` lists them");
    cmd.add_option("--samples", o.samples, "Multisample count (1 = none)")->check(integerIn(1, 64));
    cmd.add_option("--gltf-camera", o.gltfCamera,
                   "Start from camera N of the model (a model file, or the scene's first import), placed by its "
                   "node after --set; the options below then change it")
        ->type_name("N");
    cmd.add_option("--eye", o.eye, "Camera eye X,Y,Z (replaces the scene's)");
    cmd.add_option("--center", o.center, "Camera centre X,Y,Z, the point looked at");
    cmd.add_option("--up", o.up, "Camera up X,Y,Z");
    cmd.add_option("--fovy", o.fovy, "Vertical field of view in degrees");
    cmd.add_option("--ortho", o.ortho,
                   "Orthographic projection (glOrtho) with a view HEIGHT units high, as wide as the image's aspect "
                   "makes it; not with --fovy")
        ->type_name("HEIGHT");
    cmd.add_flag("--fit", o.fit,
                 "Fit the camera to what is drawn (after --set), looking from its direction after the options above");
    cmd.add_flag("--validate", o.validate, "Enable the Khronos validation layer; any message fails the run");
}

// On every command that reads files (docs/limits.md, "Rendering untrusted files").
void addConfineOption(CLI::App& cmd, std::filesystem::path& folder) {
    cmd.add_option("--confine", folder,
                   "Read no file outside DIR (after symlinks): for models one does not trust; default "
                   "VKPHONG_CONFINE, else unconfined")
        ->type_name("DIR");
}

// compare's rule, on compare and on capture (for --ref); returned for `needs`.
std::vector<CLI::Option*> addCompareRule(CLI::App& cmd, vkphong::render::CompareRule& rule) {
    return {cmd.add_option("--tolerance", rule.tolerance, "A channel may differ by this much (0..255)")
                ->check(integerIn(0, 255)),
            cmd.add_option("--max-fraction", rule.maxFraction,
                           "The fraction of pixels (0..1) that may differ by more than the tolerance")
                ->check(numberIn(0.0, 1.0))};
}

// CLI.md, "Additions": batch; docs/batch.md. Checked and parsed by runBatchCapture.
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

CLI::App* addCaptureCommand(CLI::App& app, CaptureOptions& capture) {
    CLI::App* cmd = app.add_subcommand("capture", "Render one frame headlessly to a PNG");
    addRenderOptions(*cmd, capture.render);
    cmd->add_option("-o,--output", capture.output, "Output PNG file (a batch: a %04d pattern, or - for raw frames)")
        ->required();
    cmd->add_flag("--timings", capture.timings, "Print phase timings to stderr (for bench/)");
    cmd->add_flag("--no-metadata", capture.noMetadata, "Write no provenance tEXt chunks (vkphong info FILE.png shows them)");
    CLI::Option* ref = cmd->add_option("--ref", capture.reference.ref,
                                       "Compare with this PNG: exit 3 on a mismatch, the difference image beside the output");
    for (CLI::Option* option : addCompareRule(*cmd, capture.reference.rule)) option->needs(ref);
    addBatchOptions(*cmd, capture.batch);
    return cmd;
}

CLI::App* addCompareCommand(CLI::App& app, CompareOptions& compare) {
    CLI::App* cmd = app.add_subcommand("compare", "Compare two PNGs' pixels: exit 0 if they agree, 3 if they differ");
    cmd->add_option("a", compare.a, "First PNG")->required();
    cmd->add_option("b", compare.b, "Second PNG")->required();
    addCompareRule(*cmd, compare.rule);
    cmd->add_option("--diff", compare.diff, "Write a heat map of the differences (black where equal) to this PNG");
    return cmd;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"vkphong: hierarchical modelling and Phong shading on Vulkan"};
    app.require_subcommand(1);
    app.set_version_flag("--version", kVersion);
    app.option_defaults()->always_capture_default();  // --help shows 1280, diffuse, 1 sample

    std::filesystem::path confine;  // --confine DIR, on each command
    CaptureOptions capture;
    capture.commandLine.assign(argv, argv + argc);
    CLI::App* captureCmd = addCaptureCommand(app, capture);
    addConfineOption(*captureCmd, confine);

    ViewOptions view;
    CLI::App* viewCmd = app.add_subcommand("view", "Open the scene in a window (orbit camera, sliders, reload)");
    addRenderOptions(*viewCmd, view.render);
    viewCmd->add_option("--frames", view.frames, "Quit after this many presented frames (0: run until closed)")
        ->check(integerIn(0, 1 << 30));
    viewCmd->add_option("--screenshot", view.screenshot, "Write the last presented frame to this PNG");
    viewCmd->add_flag("--no-ui", view.noUi, "Start with the panel hidden (F1 toggles it)");
    viewCmd->add_flag("--no-metadata", view.noMetadata, "Screenshots (--screenshot, F12) without provenance tEXt chunks");
    view.commandLine.assign(argv, argv + argc);
    addConfineOption(*viewCmd, confine);
    viewCmd->add_flag("--no-vsync", view.noVsync, "Present with MAILBOX or IMMEDIATE instead of FIFO");
    viewCmd->add_flag("--bench", view.bench, "Print median and p99 frame time at exit");
    viewCmd->add_option("--resize-script", view.resizes, "Test hook: window sizes WxH, applied one every 10 frames")
        ->group("");  // hidden from --help
    viewCmd->add_option("--report-every", view.reportEvery, "Bench hook: frame count and resident memory every N frames")
        ->check(integerIn(0, 1 << 30))
        ->group("");

    std::vector<std::filesystem::path> shaderFiles;
    CLI::App* shaderCmd = app.add_subcommand("shader", "Work with GLSL shaders");
    shaderCmd->require_subcommand(1);
    CLI::App* checkCmd = shaderCmd->add_subcommand("check", "Compile shaders and check their interface against the host");
    checkCmd->add_option("files", shaderFiles, "GLSL files (.vert, .frag)")->required();
    addConfineOption(*checkCmd, confine);

    std::string infoDevice;
    std::filesystem::path infoFile;
    CLI::App* infoCmd = app.add_subcommand("info", "List Vulkan devices, the one chosen, and its limits; "
                                                   "or, given a PNG, print its vkphong metadata");
    infoCmd->add_option("--device", infoDevice, "Device name substring to choose");
    infoCmd->add_option("file", infoFile, "A PNG whose vkphong metadata to print (then no device is listed)");
    addConfineOption(*infoCmd, confine);

    CompareOptions compare;
    CLI::App* compareCmd = addCompareCommand(app, compare);
    addConfineOption(*compareCmd, confine);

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
        if (*captureCmd) return runCapture(capture);
        if (*viewCmd) return runView(view);
        if (*checkCmd) return runShaderCheck(shaderFiles);
        if (*compareCmd) return runCompare(compare);
        if (!infoFile.empty()) return runPngInfo(infoFile);
        return runInfo(infoDevice);
    });
}
