// A soak of `vkphong view`: 10000 frames without vsync on its own Xvfb, the panel shown,
// a fragment shader hot-reloaded every 500 frames and the window resized every 1000 (by
// xdotool, as a user would), with the viewer's resident memory sampled every 100
// frames. Prints the samples and the growth per 1000 frames from frame 2000 on,
// comparing samples at the same window size (the first 2000 frames are warm-up: both
// sizes' targets and the pipelines get made).
//
//   build/bench/soak_bench [--frames N] [--no-reload] [--no-resize]
//
// State LP_NUM_THREADS with every figure.
#include "process.h"
#include "run_command.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using vkphong::test::Process;
using vkphong::test::runCommand;

// frame -> resident KiB, from the viewer's "frame N, resident R KiB" lines.
std::map<int, long> samples(const std::string& out) {
    std::map<int, long> found;
    static const std::regex line("frame ([0-9]+), resident ([0-9]+) KiB");
    for (auto it = std::sregex_iterator(out.begin(), out.end(), line); it != std::sregex_iterator(); ++it)
        found[std::stoi((*it)[1])] = std::stol((*it)[2]);
    return found;
}

std::string readText(const fs::path& path) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Resident growth per 1000 frames between the samples at frames that are multiples of
// 2000 from 2000 on: the same window size (resizes alternate every 1000 frames) and the
// same distance from the last reload, so only what accumulates shows.
double growthPer1000(const std::map<int, long>& s) {
    const auto first = s.find(2000);
    auto last = s.end();
    for (auto it = s.begin(); it != s.end(); ++it)
        if (it->first % 2000 == 0) last = it;
    if (first == s.end() || last == s.end() || last->first == first->first) return 0.0;
    return 1000.0 * double(last->second - first->second) / double(last->first - first->first);
}

}  // namespace

int main(int argc, char** argv) {
    int frames = 10000;
    bool reload = true, resize = true;  // --no-reload / --no-resize: to find what grows
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--frames" && i + 1 < argc) frames = std::atoi(argv[++i]);
        if (arg == "--no-reload") reload = false;
        if (arg == "--no-resize") resize = false;
    }
    const fs::path dir = fs::temp_directory_path() / ("vkphong-soak-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path frag = dir / "soak.frag";
    const std::string shader = readText(fs::path(VKPHONG_SOURCE_DIR) / "shaders/template.frag");
    std::ofstream(frag) << shader;

    vkphong::test::Xvfb xvfb;
    const std::vector<std::string> env{"DISPLAY=" + xvfb.display()};
    Process viewer(VKPHONG_BINARY,
                   {"view", std::string(VKPHONG_SOURCE_DIR) + "/assets/scenes/robot_arm.json", "--frames",
                    std::to_string(frames), "--no-vsync", "--frag", frag.string(), "--report-every", "100", "--width",
                    "1280", "--height", "720"},
                   env);
    if (!viewer.waitForOutput("surface format", 60)) {
        std::fprintf(stderr, "soak_bench: the viewer did not start:\n%s\n", viewer.err().c_str());
        return 1;
    }
    const std::string window = runCommand("/usr/bin/xdotool", {"search", "--sync", "--name", "^vkphong"}, env).out;
    const std::string windowId = window.substr(0, window.find('\n'));

    int edits = 0, resizes = 0, lastFrame = 0;
    const auto start = std::chrono::steady_clock::now();
    while (lastFrame < frames) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        const std::map<int, long> s = samples(viewer.out());
        if (s.empty() || s.rbegin()->first == lastFrame) {
            if (std::chrono::steady_clock::now() - start > std::chrono::minutes(20)) break;
            continue;
        }
        lastFrame = s.rbegin()->first;
        while (reload && (edits + 1) * 500 <= lastFrame && (edits + 1) * 500 < frames) {
            std::ofstream(frag) << shader << "// edit " << ++edits << "\n";
        }
        while (resize && (resizes + 1) * 1000 <= lastFrame && (resizes + 1) * 1000 < frames) {
            const bool small = ++resizes % 2 == 1;
            runCommand("/usr/bin/xdotool", {"windowsize", windowId, small ? "800" : "1280", small ? "450" : "720"}, env);
        }
    }
    const int status = viewer.wait();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::map<int, long> s = samples(viewer.out());
    std::size_t reloads = 0;
    for (std::size_t at = viewer.out().find("shaders reloaded"); at != std::string::npos;
         at = viewer.out().find("shaders reloaded", at + 1))
        ++reloads;

    const char* threads = std::getenv("LP_NUM_THREADS");
    std::printf("soak: %d frames in %.1f s, %zu shader reloads, %d resizes, exit %d (LP_NUM_THREADS=%s)\n", lastFrame,
                seconds, reloads, resizes, status, threads ? threads : "unset");
    for (const auto& [frame, kib] : s)
        if (frame % 1000 == 0) std::printf("  frame %5d: resident %ld KiB\n", frame, kib);
    std::printf("growth from frame 2000 on, at equal window sizes: %.1f KiB per 1000 frames\n", growthPer1000(s));
    fs::remove_all(dir);
    return status == 0 && (reloads > 0 || !reload) ? 0 : 1;
}
