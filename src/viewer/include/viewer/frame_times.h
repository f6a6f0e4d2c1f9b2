// Time between presents: every frame for --bench (median and p99 at exit), the median
// of the last 60 for the panel.
#pragma once

#include <chrono>
#include <cstdio>
#include <deque>
#include <vector>

namespace vkphong::viewer {

class FrameTimes {
public:
    explicit FrameTimes(bool keepAll) : keepAll_(keepAll) {}
    // Call after each present; `presented` counts them from 1.
    void tick(int presented);
    float recentMedianMs() const { return medianMs_; }
    // "vkphong view: N frames, median M ms, p99 P ms (LP_NUM_THREADS=...)", if kept.
    void print(std::FILE* out) const;

private:
    using Clock = std::chrono::steady_clock;
    bool keepAll_;
    std::vector<double> all_;
    std::deque<double> recent_;
    float medianMs_ = 0.0f;
    Clock::time_point last_ = Clock::now();
};

}  // namespace vkphong::viewer
