// Progress of a batch on stderr (`--progress`, docs/cli.md "Additions"): `bar` redraws one
// line (frames done/total, frames/s, time left); `jsonl` writes a JSON line per finished
// frame; `none` nothing; `auto` is `bar` on a terminal and `none` otherwise. A closing
// summary (frames, seconds, frames/s) ends `bar` and `jsonl` (there as a JSON line).
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace vkphong::capture {

class BatchProgress {
public:
    enum class Style { None, Bar, Jsonl };
    // Throws UsageError for a word other than auto, bar, jsonl, none.
    static Style styleOption(const std::string& word, bool stderrIsTerminal);

    BatchProgress(Style style, std::size_t total);

    // The clock for frames/s and the time left starts here (after the device is made).
    void begin() { start_ = std::chrono::steady_clock::now(); }

    // A frame of this shard is finished: rendered and written, or skipped as complete.
    void finished(std::size_t index, const std::string& file, bool skipped);
    // The last line: "vkphong: 240 frames (0 skipped) in 6.2 s, 38.7 frames/s".
    void summary(bool interrupted) const;

    // Frames rendered per second since the first frame began (skipped ones excluded).
    double framesPerSecond() const;

private:
    void drawBar() const;

    Style style_;
    std::size_t total_, done_ = 0, skipped_ = 0;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace vkphong::capture
