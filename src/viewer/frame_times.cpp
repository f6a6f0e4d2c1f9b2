#include "viewer/frame_times.h"

#include "view_message.h"

#include <algorithm>
#include <cstdlib>

namespace vkphong::viewer {
namespace {

double median(const std::deque<double>& values) {
    std::vector<double> sorted(values.begin(), values.end());
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
    return sorted[sorted.size() / 2];
}

}  // namespace

void FrameTimes::tick(int presented) {
    const Clock::time_point now = Clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    if (presented < 2) return;  // the first frame includes lavapipe's shader compilation
    if (keepAll_) all_.push_back(ms);
    recent_.push_back(ms);
    if (recent_.size() > 60) recent_.pop_front();
    medianMs_ = float(median(recent_));
}

void FrameTimes::print(std::FILE* out) const {
    if (all_.empty()) return;
    std::vector<double> ms = all_;
    std::sort(ms.begin(), ms.end());
    const char* threads = std::getenv("LP_NUM_THREADS");
    viewMessage(out, "%zu frames, median %.3f ms, p99 %.3f ms (LP_NUM_THREADS=%s)", ms.size(), ms[ms.size() / 2],
                ms[std::min(ms.size() - 1, ms.size() * 99 / 100)], threads ? threads : "unset");
}

}  // namespace vkphong::viewer
