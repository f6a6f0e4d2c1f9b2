// What point and spot lights cost against directional ones, in one command: for 1, 4 and
// 8 lights, assets/scenes/robot_arm_lamp.json lit by its spot lamp plus point lights
// ("lamp") against the same scene lit by as many directional lights ("directional"),
// and the lecture's directional-only robot_arm.json for reference. Each variant is
// timed as `vkphong capture --timings` (wall and render phase) and as the viewer's frame
// time (`vkphong view --frames F --no-vsync --bench --no-ui`, median), the variants
// alternating run by run (A/B), medians over the runs. The ratio lamp / directional at
// the same count is the cost of positional lights (target: at most 1.3x).
//
//   build/bench/light_bench [--runs N] [--frames F] [--threads T] [--binary VKPHONG]
//
// The viewer needs X: DISPLAY if set (e.g. `Xvfb :93 -screen 0 1280x1024x24 &` and
// DISPLAY=:93), else an Xvfb of its own. LP_NUM_THREADS is pinned (default 2) and printed.
#include "process.h"
#include "run_command.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using vkphong::test::runCommand;

json readJson(const fs::path& path) {
    std::ifstream in(path);
    return json::parse(in);
}

json& lampLights(json& scene) {  // root > base > upper_arm > lower_arm > lamp
    return scene["root"]["children"][1]["children"][0]["children"][0]["children"][0]["lights"];
}

// The lamp scene with its spot and n - 1 point lights on a circle above the arm.
json lampVariant(json scene, int n) {
    json& lights = scene["lighting"]["lights"];
    lights = json::array();
    for (int i = 1; i < n; ++i) {
        const double a = 6.2831853 * i / n;
        lights.push_back({{"type", "point"}, {"position", {4 * std::cos(a), 3.0, 4 * std::sin(a)}},
                          {"intensity", {0.5, 0.5, 0.5}}, {"attenuation", {1, 0, 0.05}}});
    }
    return scene;
}

// The same scene, its lamp removed, lit by n directional lights instead.
json directionalVariant(json scene, int n) {
    lampLights(scene) = json::array();
    json& lights = scene["lighting"]["lights"];
    lights = json::array();
    for (int i = 0; i < n; ++i) {
        const double a = 6.2831853 * i / n;
        lights.push_back({{"type", "directional"}, {"to_light", {std::cos(a), 2.0, std::sin(a)}},
                          {"intensity", {0.3, 0.3, 0.3}}});
    }
    return scene;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

struct Variant {
    std::string label;
    fs::path file;
    std::vector<double> wall, render, frame;  // ms, one per run
};

struct Settings {
    std::string binary = VKPHONG_BINARY;
    int runs = 7, frames = 300;
    std::string threads = "2";
    std::vector<std::string> env;
    fs::path png;
};

double number(const std::string& text, const std::regex& pattern) {
    std::smatch m;
    if (!std::regex_search(text, m, pattern)) return -1;
    return std::stod(m[1]);
}

// One capture and one viewer run of `v`, appended to its samples.
void runOnce(Variant& v, const Settings& s) {
    const auto start = std::chrono::steady_clock::now();
    const auto capture = runCommand(s.binary, {"capture", v.file.string(), "-o", s.png.string(), "--width", "1280",
                                               "--height", "720", "--timings"}, s.env);
    v.wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    // The render: its recording and the device's part (--timings' "record" and "gpu").
    static const std::regex record("vkphong-timing record ([0-9.e+-]+)"), gpu("vkphong-timing gpu ([0-9.e+-]+)");
    v.render.push_back(1e3 * (number(capture.err, record) + number(capture.err, gpu)));
    const auto view = runCommand(s.binary, {"view", v.file.string(), "--frames", std::to_string(s.frames), "--no-vsync",
                                            "--bench", "--no-ui", "--width", "1280", "--height", "720"}, s.env);
    static const std::regex frame("frames, median ([0-9.]+) ms");
    v.frame.push_back(number(view.out + view.err, frame));
    if (capture.status != 0 || view.status != 0 || v.frame.back() < 0) {
        std::fprintf(stderr, "light_bench: %s failed:\n%s%s\n", v.label.c_str(), capture.err.c_str(), view.err.c_str());
        std::exit(1);
    }
}

void printRow(const Variant& v, const Variant* against) {
    std::printf("%-16s capture wall %7.1f ms  render %6.1f ms  view frame %6.2f ms", v.label.c_str(), median(v.wall),
                median(v.render), median(v.frame));
    if (against)
        std::printf("   vs %s: render %.2fx, frame %.2fx", against->label.c_str(),
                    median(v.render) / median(against->render), median(v.frame) / median(against->frame));
    std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
    Settings s;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string a = argv[i];
        if (a == "--runs") s.runs = std::atoi(argv[i + 1]);
        else if (a == "--frames") s.frames = std::atoi(argv[i + 1]);
        else if (a == "--threads") s.threads = argv[i + 1];
        else if (a == "--binary") s.binary = argv[i + 1];
    }
    const fs::path dir = fs::temp_directory_path() / ("vkphong-light-bench-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    s.png = dir / "out.png";
    std::unique_ptr<vkphong::test::Xvfb> xvfb;
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display) xvfb = std::make_unique<vkphong::test::Xvfb>();
    const std::string shownDisplay = xvfb ? xvfb->display() : std::string(display);
    s.env = {"DISPLAY=" + shownDisplay, "LP_NUM_THREADS=" + s.threads};

    const fs::path scenes = fs::path(VKPHONG_SOURCE_DIR) / "assets/scenes";
    const json lamp = readJson(scenes / "robot_arm_lamp.json");
    std::vector<Variant> variants{{"robot_arm (1 dir)", scenes / "robot_arm.json", {}, {}, {}}};
    for (int n : {1, 4, 8}) {
        const std::string count = std::to_string(n);
        std::ofstream(dir / ("dir" + count + ".json")) << directionalVariant(lamp, n).dump(1);
        std::ofstream(dir / ("lamp" + count + ".json")) << lampVariant(lamp, n).dump(1);
        variants.push_back({"directional x" + count, dir / ("dir" + count + ".json"), {}, {}, {}});
        variants.push_back({"lamp x" + count, dir / ("lamp" + count + ".json"), {}, {}, {}});
    }
    std::printf("%s: capture 1280 x 720 and view 1280 x 720 (%d frames, panel hidden), %d alternating runs, "
                "LP_NUM_THREADS=%s, DISPLAY=%s\n",
                s.binary.c_str(), s.frames, s.runs, s.threads.c_str(), shownDisplay.c_str());
    for (Variant& v : variants) runOnce(v, s);  // warm-up: lavapipe's shader cache, the file cache
    for (Variant& v : variants) v.wall.clear(), v.render.clear(), v.frame.clear();
    for (int r = 0; r < s.runs; ++r)
        for (Variant& v : variants) runOnce(v, s);
    printRow(variants[0], nullptr);
    for (std::size_t i = 1; i + 1 < variants.size(); i += 2) {
        printRow(variants[i], &variants[0]);
        printRow(variants[i + 1], &variants[i]);
    }
    fs::remove_all(dir);
    return 0;
}
