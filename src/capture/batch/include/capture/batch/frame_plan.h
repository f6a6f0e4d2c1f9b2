// The frames of a batch capture (docs/cli.md, "Additions"): `--frames A:B` at `--fps F`,
// `--sweep NAME=START:STOP:COUNT` (several: their product, the last varying fastest;
// --frames outermost), or `--params FILE.jsonl` (one frame per line). Frames are
// numbered 0..T-1 in that order. The plan is computed per index, never stored as a
// list, so a million-frame sweep costs no memory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace vkphong::batch {

// One frame: its number, its clock and the parameter values it sets (after the
// command's --set, in this order; the caller clamps them as --set does).
struct FrameSpec {
    std::size_t index = 0;
    float time = 0.0f;  // seconds
    std::vector<std::pair<std::string, float>> values;
};

// --frames A:B: animation frames A..B inclusive, integers, 0 <= A <= B.
struct FrameRange {
    int64_t first = 0, last = 0;
};
FrameRange parseFrameRange(std::string_view text);  // throws BatchError

// --sweep NAME=START:STOP:COUNT: COUNT >= 1 values evenly spaced from START to STOP
// inclusive (COUNT = 1: START alone).
struct Sweep {
    std::string name;
    float start = 0.0f, stop = 0.0f;
    uint32_t count = 1;
};
Sweep parseSweep(std::string_view text);  // throws BatchError
// Value k of the sweep: START + k * (STOP - START) / (COUNT - 1), computed in double,
// exactly STOP for the last.
float sweepValue(const Sweep& sweep, uint32_t k);

struct BatchRequest {
    std::optional<FrameRange> frames;
    float fps = 24.0f;
    std::vector<Sweep> sweeps;
    std::filesystem::path params;  // empty: none; not with --frames or --sweep
    float time = 0.0f;             // --time: the clock of every frame --frames does not set
};

// Whether the command asks for a batch at all (any of --frames, --sweep, --params).
bool isBatch(const BatchRequest& request);

class FramePlan {
public:
    // Checks the request against the scene's parameter names (an unknown one is a
    // BatchError listing them) and reads --params (io::readInputFile; each line a JSON
    // object of parameter names to finite numbers, "time" the clock; blank lines are
    // skipped; an error names FILE:LINE).
    FramePlan(const BatchRequest& request, const std::vector<std::string>& parameterNames);

    std::size_t count() const { return count_; }
    FrameSpec frame(std::size_t index) const;  // index < count()

private:
    BatchRequest request_;
    std::vector<FrameSpec> paramsLines_;  // --params only
    std::size_t count_ = 0;
};

}  // namespace vkphong::batch
