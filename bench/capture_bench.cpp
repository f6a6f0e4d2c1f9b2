// Times `vkphong capture` end to end, one process per run, and splits each run into
// the phases the binary reports with --timings. Prints medians, peak RSS, and the
// ratio against a baseline run in the same command: the same capture of a scene
// with no geometry (the fixed cost of a Vulkan process: instance, device, pipeline,
// readback, PNG).
//
//   build/bench/capture_bench [--runs N] [--width W] [--height H] [--binary VKPHONG] [SCENE]
//
// --binary times another build of vkphong (an A/B comparison in one command).
//
// State LP_NUM_THREADS with every figure: lavapipe's timings depend on it.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

struct Run {
    double wall = 0;           // seconds, fork to exit
    double peakMiB = 0;        // the child's maximum resident set
    std::map<std::string, double> phases;
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

Run runOnce(const std::vector<std::string>& args) {
    char errName[] = "/tmp/vkphong-bench-XXXXXX";
    const int errFd = ::mkstemp(errName);
    std::vector<char*> argv;
    std::vector<std::string> owned = args;
    for (auto& a : owned) argv.push_back(a.data());
    argv.push_back(nullptr);
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::dup2(errFd, 2);
        ::execv(argv[0], argv.data());
        std::_Exit(127);
    }
    int status = 0;
    rusage usage{};
    ::wait4(pid, &status, 0, &usage);
    Run run;
    run.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run.peakMiB = double(usage.ru_maxrss) / 1024.0;
    ::close(errFd);
    std::ifstream err(errName);
    for (std::string line; std::getline(err, line);) {
        std::istringstream words(line);
        std::string tag, phase;
        double seconds = 0;
        if (words >> tag >> phase >> seconds && tag == "vkphong-timing") run.phases[phase] = seconds;
        else std::fprintf(stderr, "%s\n", line.c_str());
    }
    std::remove(errName);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::fprintf(stderr, "capture_bench: %s failed\n", args[0].c_str());
        std::exit(1);
    }
    return run;
}

struct Summary {
    double wall, peak;
    std::map<std::string, double> phases;
};

Summary measure(const std::vector<std::string>& args, int runs) {
    std::vector<double> walls, peaks;
    std::map<std::string, std::vector<double>> phases;
    runOnce(args);  // warm the file cache and lavapipe's shader cache alike for every run
    for (int i = 0; i < runs; ++i) {
        const Run r = runOnce(args);
        walls.push_back(r.wall);
        peaks.push_back(r.peakMiB);
        for (const auto& [name, s] : r.phases) phases[name].push_back(s);
    }
    Summary s{median(walls), median(peaks), {}};
    for (const auto& [name, v] : phases) s.phases[name] = median(v);
    return s;
}

void print(const char* label, const Summary& s, const Summary* baseline) {
    std::printf("%-10s wall %7.1f ms", label, s.wall * 1e3);
    if (baseline) std::printf(" (%.2fx baseline)", s.wall / baseline->wall);
    std::printf("   peak RSS %6.1f MiB\n", s.peak);
    // capture --timings' phases in order; "scene" and "render" are a baseline's from before they were split.
    for (const char* phase : {"load", "traversal", "setup", "scene", "instance", "device", "pipeline", "record", "gpu",
                              "render", "cache", "readback", "png", "teardown", "write"})
        if (s.phases.count(phase)) std::printf("    %-14s %7.1f ms\n", phase, s.phases.at(phase) * 1e3);
}

}  // namespace

int main(int argc, char** argv) {
    int runs = 15;
    std::string width = "1280", height = "720";
    std::string scene = VKPHONG_SOURCE_DIR "/assets/scenes/robot_arm.json";
    std::string binary = VKPHONG_BINARY;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--runs" && i + 1 < argc) runs = std::atoi(argv[++i]);
        else if (a == "--width" && i + 1 < argc) width = argv[++i];
        else if (a == "--height" && i + 1 < argc) height = argv[++i];
        else if (a == "--binary" && i + 1 < argc) binary = argv[++i];
        else scene = a;
    }
    const std::string out = "/tmp/vkphong-bench-" + std::to_string(::getpid()) + ".png";
    auto args = [&](const std::string& file) {
        return std::vector<std::string>{binary, "capture", file, "-o", out, "--width", width,
                                        "--height", height, "--timings"};
    };
    const char* threads = std::getenv("LP_NUM_THREADS");
    std::printf("%s capture, %s x %s, median of %d processes, LP_NUM_THREADS=%s\n", binary.c_str(), width.c_str(),
                height.c_str(), runs, threads ? threads : "(unset: lavapipe default)");
    const Summary baseline = measure(args(VKPHONG_SOURCE_DIR "/bench/empty.json"), runs);
    const Summary capture = measure(args(scene), runs);
    print("baseline", baseline, nullptr);
    print("scene", capture, &baseline);
    std::remove(out.c_str());
    return 0;
}
