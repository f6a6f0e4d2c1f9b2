// vkphong: the command line (CLI.md). Each subcommand's work lives in its own file;
// this file only declares the options and dispatches.
#include "capture.h"
#include "cli_checks.h"
#include "errors.h"
#include "info.h"
#include "shader_check.h"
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

}  // namespace


namespace vkphong::app {
extern const char* const kVersion;  // "vkphong 0.2.0 (git COMMIT)", generated at build time
}

int main(int argc, char** argv) {
    CLI::App app{"vkphong: hierarchical modelling and Phong shading on Vulkan"};
    app.require_subcommand(1);
    app.set_version_flag("--version", kVersion);
    app.option_defaults()->always_capture_default();  // --help shows 1280, diffuse, 1 sample

    CaptureOptions capture;
    CLI::App* captureCmd = app.add_subcommand("capture", "Render one frame headlessly to a PNG");
    addRenderOptions(*captureCmd, capture.render);
    captureCmd->add_option("-o,--output", capture.output, "Output PNG file")->required();
    captureCmd->add_flag("--timings", capture.timings, "Print phase timings to stderr (for bench/)");

    ViewOptions view;
    CLI::App* viewCmd = app.add_subcommand("view", "Open the scene in a window (orbit camera, sliders, reload)");
    addRenderOptions(*viewCmd, view.render);
    viewCmd->add_option("--frames", view.frames, "Quit after this many presented frames (0: run until closed)")
        ->check(integerIn(0, 1 << 30));
    viewCmd->add_option("--screenshot", view.screenshot, "Write the last presented frame to this PNG");
    viewCmd->add_flag("--no-ui", view.noUi, "Start with the panel hidden (F1 toggles it)");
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

    std::string infoDevice;
    CLI::App* infoCmd = app.add_subcommand("info", "List Vulkan devices, the one chosen, and its limits");
    infoCmd->add_option("--device", infoDevice, "Device name substring to choose");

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
        if (*captureCmd) return runCapture(capture);
        if (*viewCmd) return runView(view);
        if (*checkCmd) return runShaderCheck(shaderFiles);
        return runInfo(infoDevice);
    });
}
