// The OSMesa side of bench/scale_bench.py: a scene file loaded by vkphong's own loader and
// drawn by the fixed-function GL reference of tests/glref (gl_reference.cpp, what the GL
// reference test compares captures with), then encoded with capture's PNG encoder and
// written: the work of one `vkphong capture`, done by a legacy GL program.
//
//   scale_gl SCENE.json OUT.png WIDTH HEIGHT [REPEAT]
//
// Phases on stderr as capture's --timings prints them ("scale-gl-timing PHASE SECONDS"):
// load (file to scene::Scene), draw (context, traversal, immediate-mode draws, glFinish,
// the row flip; REPEAT draws, each printed), png, write. REPEAT (default 1) shows what a
// draw costs once OSMesa's context and code are warm; the image written is the last one.
#include "gl_reference.h"

#include "image/png_file.h"
#include "scenefile/loader.h"

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

class Phases {
public:
    void mark(const char* phase) {
        const Clock::time_point now = Clock::now();
        std::fprintf(stderr, "scale-gl-timing %s %.6f\n", phase, std::chrono::duration<double>(now - last_).count());
        last_ = now;
    }

private:
    Clock::time_point last_ = Clock::now();
};

// A positive whole number or nothing: the bench passes only what it means.
unsigned positive(const char* text, const char* what) {
    char* end = nullptr;
    const unsigned long value = std::strtoul(text, &end, 10);
    if (*text == '\0' || *end != '\0' || value == 0 || value > 16384) {
        std::fprintf(stderr, "scale_gl: %s must be a whole number from 1 to 16384, not \"%s\"\n", what, text);
        std::exit(2);
    }
    return unsigned(value);
}

int run(const char* scenePath, const char* outPath, unsigned width, unsigned height, unsigned repeat) {
    Phases phases;
    const vkphong::scene::Scene scene = vkphong::scenefile::loadScene(scenePath);
    phases.mark("load");
    std::vector<std::uint8_t> rgba;
    for (unsigned k = 0; k < repeat; ++k) {
        rgba = vkphong::test::renderFixedFunctionGl(scene, width, height);
        phases.mark("draw");
    }
    const std::vector<std::uint8_t> png = vkphong::image::encodePng(width, height, rgba);
    phases.mark("png");
    std::ofstream out(outPath, std::ios::binary);
    out.write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
    if (!out.flush()) {
        std::fprintf(stderr, "scale_gl: cannot write %s\n", outPath);
        return 1;
    }
    phases.mark("write");
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 5 && argc != 6) {
        std::fprintf(stderr, "usage: scale_gl SCENE.json OUT.png WIDTH HEIGHT [REPEAT]\n");
        return 2;
    }
    const unsigned repeat = argc == 6 ? positive(argv[5], "REPEAT") : 1;
    try {
        return run(argv[1], argv[2], positive(argv[3], "WIDTH"), positive(argv[4], "HEIGHT"), repeat);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "scale_gl: %s\n", e.what());
        return 1;
    }
}
