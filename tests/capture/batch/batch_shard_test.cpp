// batch::Shard: --shard I/N, the shard a Slurm array task or a Kubernetes Indexed Job
// is, and shard I of N covering frames floor(I*T/N) .. floor((I+1)*T/N)-1.
#include "capture/batch/shard.h"

#include "batch_error_of.h"

#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <string>

namespace vkphong::batch {
namespace {

using test::batchErrorOf;

// An environment of just these variables.
Getenv environment(std::map<std::string, std::string> variables) {
    return [variables = std::move(variables)](const char* name) -> const char* {
        const auto found = variables.find(name);
        return found == variables.end() ? nullptr : found->second.c_str();
    };
}

std::string environmentErrorOf(std::map<std::string, std::string> variables,
                               std::optional<uint32_t> shardCount = std::nullopt) {
    return batchErrorOf([&] { shardFromEnvironment(environment(std::move(variables)), shardCount); });
}

void expectShard(const std::optional<Shard>& shard, uint32_t index, uint32_t count) {
    ASSERT_TRUE(shard.has_value());
    EXPECT_EQ(shard->index, index);
    EXPECT_EQ(shard->count, count);
}

TEST(BatchShard, shardsAreParsed) {
    expectShard(parseShard("0/1"), 0, 1);
    expectShard(parseShard("2/5"), 2, 5);
}

TEST(BatchShard, malformedShardsAreRefusedQuotingThem) {
    const auto errorOf = [](const char* text) { return batchErrorOf([&] { parseShard(text); }); };
    EXPECT_EQ(errorOf("5/5"), "shard 5/5: I must be below N (shards count from 0)");
    EXPECT_EQ(errorOf("0/0"), "shard 0/0: N must be at least 1");
    EXPECT_EQ(errorOf("3"), "shard 3: expected I/N, shard I of N");
    for (const char* text : {"a/2", "/3", "1/", "-1/3", "1/2/3", "1/4294967296"})
        EXPECT_EQ(errorOf(text), std::string("shard ").append(text).append(": expected I/N with I and N whole numbers"));
}

// Shards 0..N-1 of `total` frames, one after the other, cover every frame once, in order.
void expectShardsCover(uint32_t count, std::size_t total) {
    std::size_t next = 0, smallest = total, largest = 0;
    for (uint32_t i = 0; i < count; ++i) {
        const IndexRange range = shardRange({i, count}, total);
        EXPECT_EQ(range.first, next) << "shard " << i << "/" << count;
        ASSERT_LE(range.first, range.end);
        smallest = std::min(smallest, range.end - range.first);
        largest = std::max(largest, range.end - range.first);
        next = range.end;
    }
    EXPECT_EQ(next, total) << count << " shards";
    EXPECT_LE(largest - smallest, 1u) << "shards differ by at most one frame";
}

TEST(BatchShard, shardsCoverEveryFrameOnceInOrder) {
    for (uint32_t count = 1; count <= 5; ++count) expectShardsCover(count, 23);
    for (uint32_t count = 1; count <= 5; ++count) expectShardsCover(count, 2);  // some shards empty
    expectShardsCover(3, 0);
    EXPECT_EQ(shardRange({0, 1}, 23).end, 23u);
    EXPECT_EQ(shardRange({1, 5}, 23).first, 4u);  // floor(23/5)
    EXPECT_EQ(shardRange({1, 5}, 23).end, 9u);    // floor(46/5)
}

TEST(BatchShard, hugeBatchesDoNotOverflow) {
    constexpr std::size_t total = std::numeric_limits<std::size_t>::max();
    constexpr uint32_t count = std::numeric_limits<uint32_t>::max();
    __extension__ using Wide = unsigned __int128;
    const uint32_t index = count - 2;
    const IndexRange range = shardRange({index, count}, total);
    EXPECT_EQ(range.first, std::size_t(Wide(index) * total / count));
    EXPECT_EQ(range.end, std::size_t(Wide(index + 1) * total / count));
    EXPECT_EQ(shardRange({count - 1, count}, total).end, total);
}

TEST(BatchShard, noVariablesIsTheWholeBatch) {
    EXPECT_FALSE(shardFromEnvironment(environment({}), std::nullopt).has_value());
    EXPECT_FALSE(shardFromEnvironment(environment({{"SLURM_ARRAY_TASK_ID", ""}}), std::nullopt).has_value());
}

TEST(BatchShard, aSlurmArrayTaskCountsFromTheArraysMin) {
    const auto task = [](const char* id, const char* min, const char* count) {
        return shardFromEnvironment(
            environment({{"SLURM_ARRAY_TASK_ID", id}, {"SLURM_ARRAY_TASK_MIN", min}, {"SLURM_ARRAY_TASK_COUNT", count}}),
            std::nullopt);
    };
    expectShard(task("2", "0", "4"), 2, 4);
    expectShard(task("1", "1", "8"), 0, 8);  // --array=1-8
    expectShard(task("8", "1", "8"), 7, 8);
}

TEST(BatchShard, aSlurmTaskOutOfItsArrayIsRefused) {
    const auto errorOf = [](const char* id, const char* min, const char* count) {
        return environmentErrorOf(
            {{"SLURM_ARRAY_TASK_ID", id}, {"SLURM_ARRAY_TASK_MIN", min}, {"SLURM_ARRAY_TASK_COUNT", count}});
    };
    EXPECT_EQ(errorOf("9", "1", "8"),
              "SLURM_ARRAY_TASK_ID=9 is past the array's last task (SLURM_ARRAY_TASK_MIN=1, SLURM_ARRAY_TASK_COUNT=8)");
    EXPECT_EQ(errorOf("0", "1", "8"), "SLURM_ARRAY_TASK_ID=0 is below SLURM_ARRAY_TASK_MIN=1");
    EXPECT_EQ(errorOf("0", "0", "0"), "SLURM_ARRAY_TASK_COUNT=0: must be at least 1");
}

// --array=0-10:2: IDs 0, 2, .., 10 are shards 0..5 of 6; an ID off the step is refused.
TEST(BatchShard, aSteppedSlurmArrayCountsInSteps) {
    const auto stepped = [](const char* id) {
        return std::map<std::string, std::string>{{"SLURM_ARRAY_TASK_ID", id},
                                                  {"SLURM_ARRAY_TASK_MIN", "0"},
                                                  {"SLURM_ARRAY_TASK_COUNT", "6"},
                                                  {"SLURM_ARRAY_TASK_STEP", "2"}};
    };
    expectShard(shardFromEnvironment(environment(stepped("0")), std::nullopt), 0, 6);
    expectShard(shardFromEnvironment(environment(stepped("6")), std::nullopt), 3, 6);
    expectShard(shardFromEnvironment(environment(stepped("10")), std::nullopt), 5, 6);
    EXPECT_EQ(environmentErrorOf(stepped("3")),
              "SLURM_ARRAY_TASK_ID=3 is not SLURM_ARRAY_TASK_MIN=0 plus a multiple of SLURM_ARRAY_TASK_STEP=2");
    EXPECT_EQ(environmentErrorOf(stepped("12")),
              "SLURM_ARRAY_TASK_ID=12 is past the array's last task (SLURM_ARRAY_TASK_MIN=0, "
              "SLURM_ARRAY_TASK_STEP=2, SLURM_ARRAY_TASK_COUNT=6)");
    std::map<std::string, std::string> list = {{"SLURM_ARRAY_TASK_ID", "5"}, {"SLURM_ARRAY_TASK_MIN", "1"},
                                               {"SLURM_ARRAY_TASK_MAX", "7"}, {"SLURM_ARRAY_TASK_COUNT", "3"},
                                               {"SLURM_ARRAY_TASK_STEP", "1"}};  // --array=1,5,7 as Slurm 22 sets it
    EXPECT_NE(environmentErrorOf(list).find("a list of task IDs (--array=1,5,7) is not a range of shards"),
              std::string::npos);
    list["SLURM_ARRAY_TASK_MAX"] = "3";  // --array=1-3, task 2
    list["SLURM_ARRAY_TASK_ID"] = "2";
    expectShard(shardFromEnvironment(environment(list), std::nullopt), 1, 3);
    std::map<std::string, std::string> zero = stepped("0");
    zero["SLURM_ARRAY_TASK_STEP"] = "0";
    EXPECT_EQ(environmentErrorOf(zero), "SLURM_ARRAY_TASK_STEP=0: must be at least 1");
}

TEST(BatchShard, aSlurmTaskNeedsItsArraysMinAndCount) {
    EXPECT_EQ(environmentErrorOf({{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_MIN", "0"}}),
              "SLURM_ARRAY_TASK_ID=3 but SLURM_ARRAY_TASK_COUNT is not set");
    EXPECT_EQ(environmentErrorOf({{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}),
              "SLURM_ARRAY_TASK_ID=3 but SLURM_ARRAY_TASK_MIN is not set");
}

TEST(BatchShard, aVariableThatIsNotANonNegativeIntegerIsRefusedByName) {
    const std::string notInteger = " is not a non-negative integer (0 to 4294967295)";
    EXPECT_EQ(environmentErrorOf({{"SLURM_ARRAY_TASK_ID", "abc"}}), "SLURM_ARRAY_TASK_ID=abc" + notInteger);
    EXPECT_EQ(environmentErrorOf({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_MIN", "-1"},
                                  {"SLURM_ARRAY_TASK_COUNT", "4"}}),
              "SLURM_ARRAY_TASK_MIN=-1" + notInteger);
    EXPECT_EQ(environmentErrorOf({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_MIN", "0"},
                                  {"SLURM_ARRAY_TASK_COUNT", "4 "}}),
              "SLURM_ARRAY_TASK_COUNT=4 " + notInteger);
    EXPECT_EQ(environmentErrorOf({{"JOB_COMPLETION_INDEX", "1.0"}}, 4), "JOB_COMPLETION_INDEX=1.0" + notInteger);
    EXPECT_EQ(environmentErrorOf({{"JOB_COMPLETION_INDEX", "99999999999"}}, 4),
              "JOB_COMPLETION_INDEX=99999999999" + notInteger);
}

TEST(BatchShard, aKubernetesIndexedJobIsShardIndexOfShardCount) {
    expectShard(shardFromEnvironment(environment({{"JOB_COMPLETION_INDEX", "3"}}), 4), 3, 4);
    expectShard(shardFromEnvironment(environment({{"JOB_COMPLETION_INDEX", "0"}}), 1), 0, 1);
    // --shard-count says which scheme is meant, whatever Slurm variables are about.
    expectShard(shardFromEnvironment(environment({{"JOB_COMPLETION_INDEX", "1"}, {"SLURM_ARRAY_TASK_ID", "x"}}), 2),
                1, 2);
}

TEST(BatchShard, aKubernetesIndexMustBeSetAndBelowTheCount) {
    EXPECT_EQ(environmentErrorOf({{"JOB_COMPLETION_INDEX", "4"}}, 4),
              "JOB_COMPLETION_INDEX=4 is not below shardCount 4");
    EXPECT_EQ(environmentErrorOf({}, 4), "shardCount 4: JOB_COMPLETION_INDEX is not set");
    EXPECT_EQ(environmentErrorOf({{"JOB_COMPLETION_INDEX", "0"}}, 0), "shardCount 0: must be at least 1");
}

}  // namespace
}  // namespace vkphong::batch
