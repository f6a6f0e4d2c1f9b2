// capture --timings' PhaseTimer: the phases follow each other, never overlap and never go
// back, whatever another thread or a caller's measurement says.
#include "timings.h"

#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

namespace vkphong::capture {
namespace {

struct Line {
    std::string phase;
    double seconds;
};

std::vector<Line> linesOf(const std::string& err) {
    std::vector<Line> lines;
    std::istringstream in(err);
    std::string tag, phase;
    double seconds = 0;
    while (in >> tag >> phase >> seconds) {
        EXPECT_EQ(tag, "vkphong-timing");
        lines.push_back({phase, seconds});
    }
    return lines;
}

TEST(PhaseTimer, workDoneBeforeThePreviousMarkTakesNoTime) {
    const auto before = PhaseTimer::Clock::now();
    testing::internal::CaptureStderr();
    PhaseTimer timer(true);
    timer.mark("load");
    timer.markAt("instance", before);  // another thread finished it while this one loaded
    const std::vector<Line> lines = linesOf(testing::internal::GetCapturedStderr());
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_EQ(lines[0].phase, "load");
    EXPECT_EQ(lines[1].phase, "instance");
    EXPECT_EQ(lines[1].seconds, 0.0);
}

TEST(PhaseTimer, aSplitIsClampedToTheTimeSinceTheLastMark) {
    testing::internal::CaptureStderr();
    PhaseTimer timer(true);
    timer.markSplit("record", 1000.0, "gpu");  // more than has passed: all of it is "record"
    timer.markSplit("record", -1.0, "gpu");    // less than nothing: none of it
    const std::vector<Line> lines = linesOf(testing::internal::GetCapturedStderr());
    ASSERT_EQ(lines.size(), 4u);
    EXPECT_EQ(lines[0].phase, "record");
    EXPECT_LT(lines[0].seconds, 1000.0);
    EXPECT_EQ(lines[1].phase, "gpu");
    EXPECT_EQ(lines[1].seconds, 0.0);
    EXPECT_EQ(lines[2].seconds, 0.0);
    EXPECT_GE(lines[3].seconds, 0.0);
}

TEST(PhaseTimer, printsNothingUnlessEnabled) {
    testing::internal::CaptureStderr();
    PhaseTimer timer(false);
    timer.mark("load");
    timer.markSplit("record", 0.5, "gpu");
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace vkphong::capture
