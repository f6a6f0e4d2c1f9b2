#include "batch/batch_progress.h"

#include "capture/errors.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

namespace vkphong::capture {
namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

BatchProgress::Style BatchProgress::styleOption(const std::string& word, bool stderrIsTerminal) {
    if (word == "auto") return stderrIsTerminal ? Style::Bar : Style::None;
    if (word == "bar") return Style::Bar;
    if (word == "jsonl") return Style::Jsonl;
    if (word == "none") return Style::None;
    throw UsageError({Field::Progress, " " + word + ": expected auto, bar, jsonl or none"});
}

BatchProgress::BatchProgress(Style style, std::size_t total) : style_(style), total_(total) {}

double BatchProgress::framesPerSecond() const {
    const double seconds = secondsSince(start_);
    const std::size_t rendered = done_ - skipped_;
    return seconds > 0 && rendered > 0 ? double(rendered) / seconds : 0.0;
}

void BatchProgress::finished(std::size_t index, const std::string& file, bool skipped) {
    ++done_;
    if (skipped) ++skipped_;
    if (style_ == Style::Bar) drawBar();
    if (style_ != Style::Jsonl) return;
    const nlohmann::ordered_json line = {{"index", index}, {"file", file},       {"skipped", skipped},
                                 {"done", done_},  {"total", total_},    {"fps", framesPerSecond()}};
    std::fprintf(stderr, "%s\n", line.dump().c_str());
}

// [##########          ] 120/240  38.6 frames/s  3 s left
void BatchProgress::drawBar() const {
    constexpr std::size_t kWidth = 30;
    const std::size_t filled = total_ ? done_ * kWidth / total_ : kWidth;
    const double fps = framesPerSecond();
    const double left = fps > 0 ? double(total_ - done_) / fps : 0.0;
    std::fprintf(stderr, "\r[%s%s] %zu/%zu  %.1f frames/s  %.0f s left ", std::string(filled, '#').c_str(),
                 std::string(kWidth - filled, ' ').c_str(), done_, total_, fps, std::ceil(left));
    if (done_ == total_) std::fputc('\n', stderr);
    std::fflush(stderr);
}

void BatchProgress::summary(bool interrupted) const {
    if (style_ == Style::None) return;
    if (style_ == Style::Jsonl) {
        const nlohmann::ordered_json line = {{"summary", true},         {"done", done_},
                                     {"total", total_},         {"skipped", skipped_},
                                     {"seconds", secondsSince(start_)}, {"fps", framesPerSecond()},
                                     {"interrupted", interrupted}};
        std::fprintf(stderr, "%s\n", line.dump().c_str());
        return;
    }
    if (done_ != total_) std::fputc('\n', stderr);
    std::fprintf(stderr, "vkphong: %zu of %zu frames (%zu skipped) in %.2f s, %.1f frames/s%s\n", done_, total_,
                 skipped_, secondsSince(start_), framesPerSecond(), interrupted ? "; interrupted" : "");
}

}  // namespace vkphong::capture
