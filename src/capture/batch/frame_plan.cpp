#include "capture/batch/frame_plan.h"

#include "capture/batch/batch_error.h"
#include "batch_text.h"
#include "params_file.h"

#include <cmath>
#include <cstdint>

namespace vkphong::batch {
namespace {

using capture::Field;

// More frames than anyone renders (a million per second for twelve days): a number past
// it is a typo, and stopping here keeps every count far from overflowing.
constexpr uint64_t kMaxFrames = uint64_t(1) << 40;

[[noreturn]] void failFrames(std::string_view text, const std::string& what) {
    throw BatchError({Field::Frames, std::string(" ").append(text).append(": ").append(what)});
}

[[noreturn]] void failSweep(std::string_view text, const std::string& what) {
    throw BatchError({Field::Sweeps, std::string(" ").append(text).append(": ").append(what)});
}

// The sweep as it would be written, for messages about it once parsed.
std::string sweepText(const Sweep& sweep) {
    return std::string(sweep.name).append("=").append(shortestText(sweep.start)).append(":")
        .append(shortestText(sweep.stop)).append(":").append(std::to_string(sweep.count));
}

float sweepBound(std::string_view text, std::string_view bound, const char* what) {
    const auto value = parseFiniteFloat(bound);
    if (!value)
        failSweep(text, std::string(what).append(" ").append(inQuotes(bound)).append(" is not a finite number"));
    return *value;
}

std::vector<std::string_view> splitColons(std::string_view text) {
    std::vector<std::string_view> fields;
    for (std::size_t start = 0;;) {
        const std::size_t colon = text.find(':', start);
        fields.push_back(text.substr(start, colon == text.npos ? text.npos : colon - start));
        if (colon == text.npos) return fields;
        start = colon + 1;
    }
}

void checkSweeps(const std::vector<Sweep>& sweeps, const std::vector<std::string>& names) {
    for (std::size_t i = 0; i < sweeps.size(); ++i) {
        if (const std::string unknown = unknownParameter(sweeps[i].name, names); !unknown.empty())
            failSweep(sweepText(sweeps[i]), unknown);
        for (std::size_t j = 0; j < i; ++j)
            if (sweeps[j].name == sweeps[i].name) failSweep(sweepText(sweeps[i]), sweeps[i].name + " is swept twice");
    }
}

// `count` times `factor`, refused past kMaxFrames (checked before multiplying).
uint64_t timesFactor(uint64_t count, uint64_t factor) {
    if (factor > kMaxFrames / count)
        throw BatchError(
            {Field::Frames, " and ", Field::Sweeps, ": more than " + std::to_string(kMaxFrames) + " frames"});
    return count * factor;
}

uint64_t frameCount(const FrameRange& range) { return uint64_t(range.last - range.first) + 1; }

}  // namespace

FrameRange parseFrameRange(std::string_view text) {
    const auto pair = parseIntegerPair<int64_t>(text, ':');
    if (!pair) failFrames(text, "expected A:B, the first and last frame");
    const auto [first, last] = *pair;
    if (!first || !last) failFrames(text, "expected A:B with A and B whole numbers");
    if (*first < 0) failFrames(text, "the first frame must not be negative");
    if (*first > *last) failFrames(text, "the first frame must not be after the last");
    return {*first, *last};
}

Sweep parseSweep(std::string_view text) {
    const std::size_t equals = text.find('=');
    const std::vector<std::string_view> fields = equals == text.npos ? std::vector<std::string_view>{}
                                                                     : splitColons(text.substr(equals + 1));
    if (equals == 0 || fields.size() != 3) failSweep(text, "expected NAME=START:STOP:COUNT");
    Sweep sweep;
    sweep.name = std::string(text.substr(0, equals));
    sweep.start = sweepBound(text, fields[0], "START");
    sweep.stop = sweepBound(text, fields[1], "STOP");
    const auto count = parseInteger<uint32_t>(fields[2]);
    const bool digits = !fields[2].empty() && fields[2].find_first_not_of("0123456789") == fields[2].npos;
    if (!count && digits)  // a whole number, too large for the count
        failSweep(text, std::string("COUNT ").append(inQuotes(fields[2])).append(" is out of range: at most ")
                            .append(std::to_string(UINT32_MAX)));
    if (!count || *count == 0)
        failSweep(text, std::string("COUNT ").append(inQuotes(fields[2])).append(" must be a whole number >= 1"));
    sweep.count = *count;
    return sweep;
}

float sweepValue(const Sweep& sweep, uint32_t k) {
    if (sweep.count <= 1 || k == 0) return sweep.start;
    if (k >= sweep.count - 1) return sweep.stop;  // exact, whatever the rounding on the way
    const double start = sweep.start, stop = sweep.stop;
    return float(start + double(k) * (stop - start) / double(sweep.count - 1));
}

bool isBatch(const BatchRequest& request) {
    return request.frames || !request.sweeps.empty() || !request.params.empty();
}

FramePlan::FramePlan(const BatchRequest& request, const std::vector<std::string>& parameterNames)
    : request_(request) {
    if (!(std::isfinite(request.fps) && request.fps > 0.0f))
        throw BatchError(
            {Field::Fps, std::string(" ").append(shortestText(request.fps)) + ": must be a finite number above 0"});
    if (!request.params.empty()) {
        if (request.frames || !request.sweeps.empty())
            throw BatchError({Field::Params, ": not with ", Field::Frames, " or ", Field::Sweeps});
        paramsLines_ = readParamsFile(request.params, parameterNames, request.time);
        count_ = paramsLines_.size();
        return;
    }
    checkSweeps(request.sweeps, parameterNames);
    uint64_t count = request.frames ? timesFactor(1, frameCount(*request.frames)) : 1;
    for (const Sweep& sweep : request.sweeps) count = timesFactor(count, sweep.count);
    count_ = std::size_t(count);
}

FrameSpec FramePlan::frame(std::size_t index) const {
    if (!paramsLines_.empty()) {
        FrameSpec spec = paramsLines_.at(index);
        spec.index = index;
        return spec;
    }
    FrameSpec spec;
    spec.index = index;
    spec.values.resize(request_.sweeps.size());
    // The index in mixed radix: the last sweep is the lowest digit, --frames the highest.
    std::size_t rest = index;
    for (std::size_t j = request_.sweeps.size(); j-- > 0;) {
        const Sweep& sweep = request_.sweeps[j];
        spec.values[j] = {sweep.name, sweepValue(sweep, uint32_t(rest % sweep.count))};
        rest /= sweep.count;
    }
    spec.time = request_.time;
    if (request_.frames) {
        const int64_t frame = request_.frames->first + int64_t(rest);
        spec.time = float(double(frame) / double(request_.fps));
    }
    return spec;
}

}  // namespace vkphong::batch
