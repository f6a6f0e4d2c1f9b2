// `capture --timings` (docs/cli.md): the phases bench/ reads, by name and in order, and
// that they account for the run. No assertion on how long anything takes.
#include "cli_fixture.h"

#include <chrono>
#include <sstream>
#include <utility>

namespace vkphong::test {
namespace {

using Phases = std::vector<std::pair<std::string, double>>;

// The "vkphong-timing PHASE SECONDS" lines of `err`, in order; any other line fails.
Phases phasesOf(const std::string& err) {
    Phases phases;
    std::istringstream lines(err);
    for (std::string line; std::getline(lines, line);) {
        std::istringstream words(line);
        std::string tag, phase;
        double seconds = -1;
        words >> tag >> phase >> seconds;
        EXPECT_EQ(tag, "vkphong-timing") << line;
        EXPECT_GE(seconds, 0.0) << line;
        phases.emplace_back(phase, seconds);
    }
    return phases;
}

std::vector<std::string> namesOf(const Phases& phases) {
    std::vector<std::string> names;
    for (const auto& [name, seconds] : phases) names.push_back(name);
    return names;
}

double totalOf(const Phases& phases, std::size_t count) {
    double total = 0;
    for (std::size_t i = 0; i < count && i < phases.size(); ++i) total += phases[i].second;
    return total;
}

class Timings : public Cli {
protected:
    // The phases of `capture ARGS --timings`, and the process's whole time (spawn to exit).
    std::pair<Phases, double> timed(std::vector<std::string> args) const {
        args.push_back("--timings");
        const auto start = std::chrono::steady_clock::now();
        const RunResult r = vkphong(args);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        EXPECT_EQ(r.status, 0) << r.err;
        return {phasesOf(r.err), wall};
    }
};

TEST_F(Timings, captureSplitsLoadTraversalRecordAndGpuInOrder) {
    const auto [phases, wall] =
        timed({"capture", kRobot, "-o", (dir / "x.png").string(), "--width", "64", "--height", "64"});
    const std::vector<std::string> expected{"load",   "traversal", "setup", "instance", "device",   "pipeline", "record",
                                            "gpu",    "cache",     "readback", "png",  "teardown", "write"};
    EXPECT_EQ(namesOf(phases), expected);
    // One after another from the capture's start to the file written: within the
    // process's time, and most of it (the rest is the program's start and exit).
    const double total = totalOf(phases, phases.size());
    EXPECT_LE(total, wall);
    EXPECT_GE(total, wall / 4) << "phases " << total << " s of " << wall << " s";
}

TEST_F(Timings, aBatchSaysTheSameWhereItApplies) {
    const auto [phases, wall] = timed({"capture", kRobot, "--sweep", "theta=0:90:2", "-o",
                                       (dir / "%d.png").string(), "--width", "32", "--height", "32"});
    const std::vector<std::string> expected{"load",   "setup",    "instance",
                                            "device", "frames",   "teardown", "frames-per-second"};
    EXPECT_EQ(namesOf(phases), expected);
    const double total = totalOf(phases, phases.size() - 1);  // not the rate
    EXPECT_LE(total, wall);
    EXPECT_GE(total, wall / 4) << "phases " << total << " s of " << wall << " s";
}

}  // namespace
}  // namespace vkphong::test
