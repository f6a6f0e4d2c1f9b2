// Phase timings for `--timings`: one line per phase on stderr, read by bench/. The phases
// follow each other on the calling thread, so they add up to its time from the timer's
// construction to the last mark.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace vkphong::capture {

class PhaseTimer {
public:
    using Clock = std::chrono::steady_clock;

    explicit PhaseTimer(bool enabled) : enabled_(enabled) {}
    // Prints the time since the previous mark (or construction) under `phase`.
    void mark(const char* phase) { markAt(phase, Clock::now()); }
    // Prints the time from the previous mark to `end` under `phase`, none if `end` is
    // earlier: for work another thread finished while this one did something else.
    void markAt(const char* phase, Clock::time_point end) {
        end = std::max(end, last_);
        print(phase, end - last_);
        last_ = end;
    }
    // The time since the previous mark in two: `firstSeconds` of it (measured by the
    // caller, clamped to the whole) under `first`, the rest under `second`.
    void markSplit(const char* first, double firstSeconds, const char* second) {
        const auto now = Clock::now();
        const auto measured = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(firstSeconds));
        const auto firstPart = std::clamp<Clock::duration>(measured, Clock::duration::zero(), now - last_);
        markAt(first, last_ + firstPart);
        markAt(second, now);
    }

private:
    void print(const char* phase, Clock::duration took) const {
        if (enabled_)
            std::fprintf(stderr, "vkphong-timing %s %.6f\n", phase, std::chrono::duration<double>(took).count());
    }

    bool enabled_;
    Clock::time_point last_ = Clock::now();
};

}  // namespace vkphong::capture
