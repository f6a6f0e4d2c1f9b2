// The scene loader alone, for bench/load_bench.py --loader: scenefile::loadScene of one
// file N times in one process (as capture calls it, with the node paths), each load's
// wall time and minor page faults printed, one line each (the scene's destruction is
// not timed). The first load is a capture's, in a fresh process; later ones reuse the
// memory the one before freed, so the benchmark runs one load per process.
//
//     load_loop SCENE N   ->   load MS FAULTS   (N lines)
//
// It calls only the loader's public interface, so the same file builds against an older
// tree for an A/B of the loader without capture's traversal and Vulkan start-up.
#include "scenefile/loader.h"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace {

long minorFaults() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_minflt;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3 || std::atoi(argv[2]) < 1) {
        std::fprintf(stderr, "usage: load_loop SCENE N (N >= 1 loads)\n");
        return 2;
    }
    const int runs = std::atoi(argv[2]);
    try {
        for (int i = 0; i < runs; ++i) {
            const long faults = minorFaults();
            const auto start = std::chrono::steady_clock::now();
            vkphong::scenefile::NodePaths paths;
            const vkphong::scene::Scene scene = vkphong::scenefile::loadScene(argv[1], {}, &paths);
            const std::chrono::duration<double, std::milli> ms = std::chrono::steady_clock::now() - start;
            std::printf("load %.3f %ld\n", ms.count(), minorFaults() - faults);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "load_loop: %s\n", e.what());
        return 1;
    }
    return 0;
}
