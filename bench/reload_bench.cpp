// Shader hot-reload latency in `vkphong view`: from the fragment shader file's new
// modification time to the first presented frame drawn with the new pipeline, median
// over repeated edits; next to the viewer's cold start (process start to first
// presented frame). Runs its own Xvfb.
//
//   build/bench/reload_bench [--edits N] [--starts N]
//
// State LP_NUM_THREADS with every figure: lavapipe's timings depend on it.
#include "process.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;
using vkphong::test::Process;

long long nowMicros() {
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
        .count();
}

long long mtimeMicros(const fs::path& file) {
    struct stat st {};
    ::stat(file.c_str(), &st);
    return static_cast<long long>(st.st_mtim.tv_sec) * 1000000 + st.st_mtim.tv_nsec / 1000;
}

// The numbers after the n-th (1-based) occurrence of `tag` in the viewer's stdout.
bool nthStamp(const Process& p, const std::string& tag, int n, long long& stamp) {
    const std::string out = p.out();
    std::size_t at = 0;
    for (int i = 0; i < n; ++i) {
        at = out.find(tag, at);
        if (at == std::string::npos) return false;
        at += tag.size();
    }
    stamp = std::atoll(out.c_str() + at);
    return true;
}

bool waitStamp(const Process& p, const std::string& tag, int n, long long& stamp, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
        if (nthStamp(p, tag, n, stamp)) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return false;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

std::vector<std::string> viewArgs(const fs::path& frag, const char* frames) {
    std::vector<std::string> args{"view", VKPHONG_SOURCE_DIR "/assets/scenes/robot_arm.json", "--frag", frag.string(),
                                  "--bench", "--no-ui", "--no-vsync", "--width", "1280", "--height", "720"};
    if (frames) args.insert(args.end(), {"--frames", frames});
    return args;
}

}  // namespace

int main(int argc, char** argv) {
    int edits = 15, starts = 7;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (std::string(argv[i]) == "--edits") edits = std::atoi(argv[i + 1]);
        if (std::string(argv[i]) == "--starts") starts = std::atoi(argv[i + 1]);
    }
    vkphong::test::Xvfb xvfb;
    const std::vector<std::string> env{"DISPLAY=" + xvfb.display()};
    const fs::path dir = fs::temp_directory_path() / ("vkphong-reload-bench-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path frag = dir / "phong.frag";
    fs::copy_file(VKPHONG_SOURCE_DIR "/shaders/phong.frag", frag);
    const std::string original = [&] { std::ifstream in(frag); std::ostringstream s; s << in.rdbuf(); return s.str(); }();

    std::vector<double> cold;
    for (int i = 0; i < starts; ++i) {
        const long long start = nowMicros();
        Process viewer(VKPHONG_BINARY, viewArgs(frag, "3"), env);
        long long first = 0;
        if (viewer.wait() != 0 || !nthStamp(viewer, "first frame presented at ", 1, first)) {
            std::fprintf(stderr, "reload_bench: the viewer failed: %s\n", viewer.err().c_str());
            return 1;
        }
        cold.push_back(double(first - start) / 1000.0);
    }

    std::vector<double> latency;
    Process viewer(VKPHONG_BINARY, viewArgs(frag, nullptr), env);
    long long stamp = 0;
    if (!waitStamp(viewer, "first frame presented at ", 1, stamp, 30)) {
        std::fprintf(stderr, "reload_bench: the viewer did not start: %s\n", viewer.err().c_str());
        return 1;
    }
    for (int i = 1; i <= edits; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(150));
        const fs::path temporary = dir / "phong.frag.swp";  // saved the way many editors do
        std::ofstream(temporary) << original << "// edit " << i << "\n";
        fs::rename(temporary, frag);
        const long long edited = mtimeMicros(frag);
        if (!waitStamp(viewer, "new shaders presented at ", i, stamp, 10)) {
            std::fprintf(stderr, "reload_bench: no reload after edit %d: %s\n", i, viewer.err().c_str());
            return 1;
        }
        latency.push_back(double(stamp - edited) / 1000.0);
    }
    viewer.stop();
    fs::remove_all(dir);

    const char* threads = std::getenv("LP_NUM_THREADS");
    std::printf("vkphong view, robot arm, 1280 x 720, LP_NUM_THREADS=%s\n", threads ? threads : "(unset)");
    std::printf("cold start to first frame: median %.1f ms over %d starts (min %.1f, max %.1f)\n", median(cold),
                starts, *std::min_element(cold.begin(), cold.end()), *std::max_element(cold.begin(), cold.end()));
    std::printf("edit to first frame with the new shader: median %.1f ms over %d edits (min %.1f, max %.1f)\n",
                median(latency), edits, *std::min_element(latency.begin(), latency.end()),
                *std::max_element(latency.begin(), latency.end()));
    return 0;
}
