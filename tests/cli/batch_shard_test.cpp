// Shards (docs/cli.md, "Additions"): --shard I/N, a Slurm array task's variables, a Kubernetes
// Indexed Job's index; shard I of N of T frames is floor(I*T/N) .. floor((I+1)*T/N)-1.
#include "batch_fixture.h"

#include <map>

namespace vkphong::test {
namespace {

using BatchCaptureShards = Batch;

const std::vector<std::string> kSweep23{"--sweep", "theta=-90:90:23", "--no-metadata"};

// Renders shard `shard` into `folder`; the frame numbers it wrote.
std::set<int> shardFrames(const fs::path& folder, const std::vector<std::string>& extra,
                          const std::vector<std::string>& env, RunResult* result = nullptr) {
    fs::create_directories(folder);
    std::vector<std::string> args = kSweep23;
    args.insert(args.end(), {"-o", (folder / "%03d.png").string()});
    args.insert(args.end(), extra.begin(), extra.end());
    args.insert(args.begin(), {"capture", kRobot, "--width", "32", "--height", "24"});
    const char* other = std::getenv("VKPHONG_TEST_BINARY");
    const RunResult r = runCommand(other && *other ? other : VKPHONG_BINARY, args, env);
    EXPECT_EQ(r.status, 0) << r.err;
    if (result) *result = r;
    std::set<int> frames;
    for (const auto& entry : fs::directory_iterator(folder)) frames.insert(std::stoi(entry.path().stem().string()));
    return frames;
}

TEST_F(BatchCaptureShards, shardsOfOneToFiveCoverEveryFrameOfTwentyThreeOnce) {
    for (int n = 1; n <= 5; ++n) {
        std::map<int, int> seen;
        for (int i = 0; i < n; ++i) {
            const fs::path folder = dir / (std::to_string(n) + "-" + std::to_string(i));
            const std::set<int> frames = shardFrames(folder, {"--shard", std::to_string(i) + "/" + std::to_string(n)}, {});
            // Contiguous, starting at floor(i*23/n).
            ASSERT_FALSE(frames.empty());
            EXPECT_EQ(*frames.begin(), i * 23 / n) << i << "/" << n;
            EXPECT_EQ(*frames.rbegin(), (i + 1) * 23 / n - 1) << i << "/" << n;
            for (int f : frames) ++seen[f];
        }
        ASSERT_EQ(seen.size(), 23u) << "N = " << n;
        for (const auto& [frame, count] : seen) EXPECT_EQ(count, 1) << "frame " << frame << ", N = " << n;
    }
}

// A shard's frame equals the same frame of the whole batch.
TEST_F(BatchCaptureShards, aShardFrameEqualsTheWholeBatchsFrame) {
    shardFrames(dir / "all", {}, {});
    shardFrames(dir / "s", {"--shard", "3/4"}, {});
    EXPECT_EQ(readPng((dir / "s" / "017.png").string()).rgba, readPng((dir / "all" / "017.png").string()).rgba);
}

// sbatch --array=4-8: task 6 is shard 2 of 5.
TEST_F(BatchCaptureShards, aSlurmArrayTaskRendersItsOwnShard) {
    const std::set<int> frames = shardFrames(
        dir / "slurm", {}, {"SLURM_ARRAY_TASK_ID=6", "SLURM_ARRAY_TASK_MIN=4", "SLURM_ARRAY_TASK_COUNT=5"});
    EXPECT_EQ(frames, (std::set<int>{9, 10, 11, 12}));  // floor(2*23/5) = 9 .. floor(3*23/5) - 1 = 12
}

TEST_F(BatchCaptureShards, aKubernetesIndexedJobRendersItsOwnShard) {
    const std::set<int> frames = shardFrames(dir / "k8s", {"--shard-count", "5"}, {"JOB_COMPLETION_INDEX=4"});
    EXPECT_EQ(frames, (std::set<int>{18, 19, 20, 21, 22}));
}

// --shard wins over the environment; a single capture ignores a Slurm array entirely.
TEST_F(BatchCaptureShards, anExplicitShardWinsAndASingleCaptureIgnoresTheArray) {
    const std::vector<std::string> slurm{"SLURM_ARRAY_TASK_ID=1", "SLURM_ARRAY_TASK_MIN=0", "SLURM_ARRAY_TASK_COUNT=2"};
    EXPECT_EQ(shardFrames(dir / "explicit", {"--shard", "0/23"}, slurm), (std::set<int>{0}));
    const RunResult single = capture(kRobot, {"-o", (dir / "one.png").string()}, slurm);
    EXPECT_EQ(single.status, 0) << single.err;
    EXPECT_TRUE(fs::exists(dir / "one.png"));
}

TEST_F(BatchCaptureShards, aBrokenShardEnvironmentIsRefusedNamingTheVariable) {
    const RunResult r = capture(kRobot, {"--sweep", "theta=0:1:2", "-o", (dir / "%d.png").string()},
                                {"SLURM_ARRAY_TASK_ID=3", "SLURM_ARRAY_TASK_MIN=0", "SLURM_ARRAY_TASK_COUNT=x"});
    expectFailure(r, 2, "SLURM_ARRAY_TASK_COUNT");
    EXPECT_EQ(filesInDir(), 0u);
}

}  // namespace
}  // namespace vkphong::test
