#include "capture/batch/shard.h"

#include "capture/batch/batch_error.h"
#include "batch_text.h"

#include <string>

namespace vkphong::batch {
namespace {

using capture::Field;
using capture::FieldText;

[[noreturn]] void failShard(std::string_view text, const char* what) {
    throw BatchError({Field::Shard, std::string(" ").append(text).append(": ").append(what)});
}

// The variable's value, or nullopt when it is not set (an empty value counts as not
// set, as for VKPHONG_MAX_INPUT_BYTES). Anything else must be a non-negative integer.
std::optional<uint32_t> variable(const Getenv& getenv, const char* name) {
    const char* text = getenv(name);
    if (!text || !*text) return std::nullopt;
    const auto value = parseInteger<uint32_t>(text);
    if (!value)
        throw BatchError(std::string(name).append("=").append(text).append(
            " is not a non-negative integer (0 to 4294967295)"));
    return value;
}

std::string setting(const char* name, uint32_t value) {
    return std::string(name).append("=").append(std::to_string(value));
}

Shard jobCompletionShard(const Getenv& getenv, uint32_t count) {
    const FieldText countText{Field::ShardCount, std::string(" ").append(std::to_string(count))};
    if (count == 0) throw BatchError(FieldText(countText) += ": must be at least 1");
    const auto index = variable(getenv, "JOB_COMPLETION_INDEX");
    if (!index) throw BatchError(FieldText(countText) += ": JOB_COMPLETION_INDEX is not set");
    if (*index >= count)
        throw BatchError(FieldText(setting("JOB_COMPLETION_INDEX", *index) + " is not below ") += countText);
    return {*index, count};
}

// A Slurm array task: its ID counts from the array's MIN, which need not be 0
// (--array=1-8), in steps of SLURM_ARRAY_TASK_STEP where Slurm sets one (--array=0-10:2
// has IDs 0, 2, .., 10: shards 0..5). A list of IDs (--array=1,5,7) does not map onto
// shards: Slurm gives it MIN 1, MAX 7, STEP 1, COUNT 3, so MAX is not MIN + (COUNT-1)
// STEP, and every task of it is refused rather than rendering the wrong frames.
Shard slurmShard(const Getenv& getenv, uint32_t id) {
    const std::string idText = setting("SLURM_ARRAY_TASK_ID", id);
    const auto min = variable(getenv, "SLURM_ARRAY_TASK_MIN");
    const auto count = variable(getenv, "SLURM_ARRAY_TASK_COUNT");
    const uint32_t step = variable(getenv, "SLURM_ARRAY_TASK_STEP").value_or(1);
    if (!min) throw BatchError(idText + " but SLURM_ARRAY_TASK_MIN is not set");
    if (!count) throw BatchError(idText + " but SLURM_ARRAY_TASK_COUNT is not set");
    const std::string minText = setting("SLURM_ARRAY_TASK_MIN", *min);
    const std::string countText = setting("SLURM_ARRAY_TASK_COUNT", *count);
    const std::string stepText = setting("SLURM_ARRAY_TASK_STEP", step);
    if (*count == 0) throw BatchError(countText + ": must be at least 1");
    if (step == 0) throw BatchError(stepText + ": must be at least 1");
    if (const auto max = variable(getenv, "SLURM_ARRAY_TASK_MAX");
        max && uint64_t(*max) != *min + uint64_t(*count - 1) * step)
        throw BatchError(setting("SLURM_ARRAY_TASK_MAX", *max) + " is not " + minText + " + (" + countText + " - 1) * " +
                         stepText + ": a list of task IDs (--array=1,5,7) is not a range of shards; use --array=A-B[:S]");
    if (id < *min) throw BatchError(idText + " is below " + minText);
    if ((id - *min) % step != 0) throw BatchError(idText + " is not " + minText + " plus a multiple of " + stepText);
    const uint32_t index = (id - *min) / step;
    if (index >= *count)
        throw BatchError(idText + " is past the array's last task (" + minText + (step == 1 ? "" : ", " + stepText) +
                         ", " + countText + ")");
    return {index, *count};
}

}  // namespace

Shard parseShard(std::string_view text) {
    const auto pair = parseIntegerPair<uint32_t>(text, '/');
    if (!pair) failShard(text, "expected I/N, shard I of N");
    const auto [index, count] = *pair;
    if (!index || !count) failShard(text, "expected I/N with I and N whole numbers");
    if (*count == 0) failShard(text, "N must be at least 1");
    if (*index >= *count) failShard(text, "I must be below N (shards count from 0)");
    return {*index, *count};
}

std::optional<Shard> shardFromEnvironment(const Getenv& getenv, std::optional<uint32_t> shardCount) {
    if (shardCount) return jobCompletionShard(getenv, *shardCount);
    if (const auto id = variable(getenv, "SLURM_ARRAY_TASK_ID")) return slurmShard(getenv, *id);
    return std::nullopt;
}

IndexRange shardRange(Shard shard, std::size_t total) {
    // floor(I*T/N) without forming I*T, which can overflow: with T = qN + r it is
    // I*q + floor(I*r/N), and I*r < N*N <= 2^64.
    const uint64_t q = total / shard.count, r = total % shard.count;
    const auto boundary = [&](uint64_t i) { return std::size_t(i * q + i * r / shard.count); };
    return {boundary(shard.index), boundary(uint64_t(shard.index) + 1)};
}

}  // namespace vkphong::batch
