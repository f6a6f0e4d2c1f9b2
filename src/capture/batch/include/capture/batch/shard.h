// Which part of a batch this process renders: `--shard I/N`, or the shard a Slurm array
// task or a Kubernetes Indexed Job is (docs/cli.md, "Additions"). Shard I of N of T frames is
// frames floor(I*T/N) .. floor((I+1)*T/N)-1, so the shards cover every frame once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>

namespace vkphong::batch {

struct Shard {
    uint32_t index = 0, count = 1;  // 0 <= index < count
};

Shard parseShard(std::string_view text);  // "I/N"; throws BatchError

// Reads the environment through `getenv` (std::getenv in the program, a map in tests).
// With `shardCount` (--shard-count N): JOB_COMPLETION_INDEX is I (it must be set and
// below N). Otherwise, with SLURM_ARRAY_TASK_ID set: I = (ID - SLURM_ARRAY_TASK_MIN) /
// SLURM_ARRAY_TASK_STEP (1 when not set), N = SLURM_ARRAY_TASK_COUNT (MIN and COUNT
// must be set, ID on the step, I in range). Otherwise nullopt: the
// whole batch. A variable that is not a non-negative integer is a BatchError naming it.
using Getenv = std::function<const char*(const char*)>;
std::optional<Shard> shardFromEnvironment(const Getenv& getenv, std::optional<uint32_t> shardCount);

// Frames [first, end) of shard `shard` of `total`.
struct IndexRange {
    std::size_t first = 0, end = 0;
};
IndexRange shardRange(Shard shard, std::size_t total);

}  // namespace vkphong::batch
