// Phase timings for `--timings`: one line per phase on stderr, read by bench/.
#pragma once

#include <chrono>
#include <cstdio>

namespace vkphong::capture {

class PhaseTimer {
public:
    explicit PhaseTimer(bool enabled) : enabled_(enabled) {}
    // Prints the time since the previous mark (or construction) under `phase`.
    void mark(const char* phase) {
        const auto now = std::chrono::steady_clock::now();
        if (enabled_)
            std::fprintf(stderr, "vkphong-timing %s %.6f\n", phase,
                         std::chrono::duration<double>(now - last_).count());
        last_ = now;
    }

private:
    bool enabled_;
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace vkphong::capture
