// batch::FramePlan and its parts: --frames A:B, --sweep NAME=START:STOP:COUNT and
// --params FILE.jsonl, numbered 0..T-1 with --frames outermost and the last sweep
// varying fastest, and every malformed request refused with a message naming it.
#include "capture/batch/frame_plan.h"

#include "batch_error_of.h"
#include "io/input_file.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace vkphong::batch {
namespace {

using test::batchErrorOf;
using Values = std::vector<std::pair<std::string, float>>;

const std::vector<std::string> kNames{"theta", "phi", "psi"};

std::string planErrorOf(const BatchRequest& request, const std::vector<std::string>& names = kNames) {
    return batchErrorOf([&] { FramePlan(request, names); });
}

TEST(BatchFrames, rangesAreParsed) {
    EXPECT_EQ(parseFrameRange("2:5").first, 2);
    EXPECT_EQ(parseFrameRange("2:5").last, 5);
    EXPECT_EQ(parseFrameRange("0:0").last, 0);
}

TEST(BatchFrames, malformedRangesAreRefusedQuotingThem) {
    const auto errorOf = [](const char* text) { return batchErrorOf([&] { parseFrameRange(text); }); };
    EXPECT_EQ(errorOf("5:2"), "frames 5:2: the first frame must not be after the last");
    EXPECT_EQ(errorOf("-1:3"), "frames -1:3: the first frame must not be negative");
    EXPECT_EQ(errorOf("7"), "frames 7: expected A:B, the first and last frame");
    for (const char* text : {"a:3", ":3", "1:", "1:2:3", "1.5:3", " 1:3", "+1:3", "1:99999999999999999999"})
        EXPECT_EQ(errorOf(text), std::string("frames ").append(text).append(": expected A:B with A and B whole numbers"));
}

TEST(BatchSweep, sweepsAreParsed) {
    const Sweep sweep = parseSweep("theta=-30:+30:5");
    EXPECT_EQ(sweep.name, "theta");
    EXPECT_EQ(sweep.start, -30.0f);
    EXPECT_EQ(sweep.stop, 30.0f);
    EXPECT_EQ(sweep.count, 5u);
    EXPECT_EQ(parseSweep("a=0.5:0.25:1").count, 1u);
}

TEST(BatchSweep, malformedSweepsAreRefusedQuotingThem) {
    const auto errorOf = [](const char* text) { return batchErrorOf([&] { parseSweep(text); }); };
    for (const char* text : {"theta", "=0:1:2", "a=0:1", "a=0:1:2:3", "a:0:1:2"})
        EXPECT_EQ(errorOf(text), std::string("sweeps ").append(text).append(": expected NAME=START:STOP:COUNT"));
    EXPECT_EQ(errorOf("a=x:1:2"), "sweeps a=x:1:2: START \"x\" is not a finite number");
    EXPECT_EQ(errorOf("a=0:inf:2"), "sweeps a=0:inf:2: STOP \"inf\" is not a finite number");
    EXPECT_EQ(errorOf("a=nan:1:2"), "sweeps a=nan:1:2: START \"nan\" is not a finite number");
    EXPECT_EQ(errorOf("a=1e39:1:2"), "sweeps a=1e39:1:2: START \"1e39\" is not a finite number");
    EXPECT_EQ(errorOf("a=0::2"), "sweeps a=0::2: STOP \"\" is not a finite number");
    for (const char* count : {"0", "-1", "1.5", "", "x", "+3"})
        EXPECT_EQ(errorOf(std::string("a=0:1:").append(count).c_str()),
                  std::string("sweeps a=0:1:").append(count).append(": COUNT \"").append(count).append(
                      "\" must be a whole number >= 1"));
    // A whole number that is too large is out of range, not "not a whole number".
    for (const char* count : {"4294967296", "99999999999999999999999"})
        EXPECT_EQ(errorOf(std::string("a=0:1:").append(count).c_str()),
                  std::string("sweeps a=0:1:").append(count).append(": COUNT \"").append(count).append(
                      "\" is out of range: at most 4294967295"));
}

TEST(BatchSweep, valuesAreEvenlySpacedWithExactEnds) {
    const Sweep tenths{"a", 0.0f, 1.0f, 11};
    EXPECT_EQ(sweepValue(tenths, 0), 0.0f);
    EXPECT_EQ(sweepValue(tenths, 5), 0.5f);
    EXPECT_EQ(sweepValue(tenths, 3), float(3.0 / 10.0));
    EXPECT_EQ(sweepValue(tenths, 10), 1.0f);
    const Sweep awkward{"a", 0.1f, 0.7f, 3};  // 0.1 + 2 * 0.3 is not 0.7 in floats
    EXPECT_EQ(sweepValue(awkward, 2), 0.7f);
    const Sweep down{"a", 10.0f, -10.0f, 5};
    for (uint32_t k = 0; k < 5; ++k) EXPECT_EQ(sweepValue(down, k), 10.0f - 5.0f * float(k));
}

TEST(BatchSweep, countOneIsStartAlone) {
    EXPECT_EQ(sweepValue(Sweep{"a", 3.0f, 9.0f, 1}, 0), 3.0f);
}

TEST(BatchPlan, framesAreOutermostAndTheLastSweepVariesFastest) {
    BatchRequest request;
    request.frames = FrameRange{2, 3};
    request.fps = 4.0f;
    request.sweeps = {parseSweep("theta=0:1:3"), parseSweep("phi=10:20:2")};
    const FramePlan plan(request, kNames);
    ASSERT_EQ(plan.count(), 12u);
    const FrameSpec first = plan.frame(0);
    EXPECT_EQ(first.index, 0u);
    EXPECT_EQ(first.time, 0.5f);  // frame 2 at 4 fps
    EXPECT_EQ(first.values, (Values{{"theta", 0.0f}, {"phi", 10.0f}}));
    EXPECT_EQ(plan.frame(1).values, (Values{{"theta", 0.0f}, {"phi", 20.0f}}));
    EXPECT_EQ(plan.frame(2).values, (Values{{"theta", 0.5f}, {"phi", 10.0f}}));
    EXPECT_EQ(plan.frame(5).values, (Values{{"theta", 1.0f}, {"phi", 20.0f}}));
    EXPECT_EQ(plan.frame(5).time, 0.5f);
    EXPECT_EQ(plan.frame(6).time, 0.75f);  // frame 3
    EXPECT_EQ(plan.frame(6).values, (Values{{"theta", 0.0f}, {"phi", 10.0f}}));
    EXPECT_EQ(plan.frame(11).index, 11u);
    EXPECT_EQ(plan.frame(11).values, (Values{{"theta", 1.0f}, {"phi", 20.0f}}));
}

TEST(BatchPlan, frameTimesAreFrameOverFps) {
    BatchRequest request;
    request.frames = FrameRange{10, 40};
    request.fps = 30.0f;
    request.time = 99.0f;  // --time does not apply where --frames sets the clock
    const FramePlan plan(request, kNames);
    ASSERT_EQ(plan.count(), 31u);
    for (std::size_t i = 0; i < plan.count(); ++i) {
        EXPECT_EQ(plan.frame(i).time, float(double(10 + i) / 30.0)) << i;
        EXPECT_TRUE(plan.frame(i).values.empty());
    }
}

TEST(BatchPlan, sweepsAloneKeepTheTimeGiven) {
    BatchRequest request;
    request.time = 1.5f;
    request.sweeps = {parseSweep("psi=-1:1:4")};
    const FramePlan plan(request, kNames);
    ASSERT_EQ(plan.count(), 4u);
    EXPECT_EQ(plan.frame(3).time, 1.5f);
    EXPECT_EQ(plan.frame(3).values, (Values{{"psi", 1.0f}}));
}

TEST(BatchPlan, whatIsABatch) {
    BatchRequest request;
    EXPECT_FALSE(isBatch(request));
    EXPECT_EQ(FramePlan(request, kNames).count(), 1u);
    request.frames = FrameRange{0, 0};
    EXPECT_TRUE(isBatch(request));
    EXPECT_TRUE(isBatch(BatchRequest{.sweeps = {Sweep{"a", 0, 1, 1}}}));
    EXPECT_TRUE(isBatch(BatchRequest{.params = "p.jsonl"}));
}

TEST(BatchPlan, anUnknownParameterIsRefusedListingTheScenes) {
    BatchRequest request;
    request.sweeps = {parseSweep("theta=0:1:2"), parseSweep("gamma=0:1:3")};
    EXPECT_EQ(planErrorOf(request), "sweeps gamma=0:1:3: no parameter \"gamma\"; the scene has theta, phi, psi");
    EXPECT_EQ(planErrorOf(request, {}), "sweeps theta=0:1:2: no parameter \"theta\"; the scene has none");
}

TEST(BatchPlan, aParameterSweptTwiceIsRefused) {
    BatchRequest request;
    request.sweeps = {parseSweep("phi=0:1:2"), parseSweep("phi=0.5:1:2")};
    EXPECT_EQ(planErrorOf(request), "sweeps phi=0.5:1:2: phi is swept twice");
}

TEST(BatchPlan, fpsMustBeFiniteAndPositive) {
    for (float fps : {0.0f, -24.0f, std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN()}) {
        BatchRequest request;
        request.frames = FrameRange{0, 1};
        request.fps = fps;
        EXPECT_NE(planErrorOf(request).find(": must be a finite number above 0"), std::string::npos) << fps;
        EXPECT_TRUE(planErrorOf(request).starts_with("fps ")) << fps;
    }
}

TEST(BatchPlan, tooManyFramesAreRefusedWithoutOverflow) {
    const std::string tooMany = "frames and sweeps: more than 1099511627776 frames";
    BatchRequest request;
    request.frames = FrameRange{0, (int64_t(1) << 40) - 1};
    EXPECT_EQ(FramePlan(request, kNames).count(), std::size_t(1) << 40);  // the limit itself is allowed
    request.frames = FrameRange{0, int64_t(1) << 40};
    EXPECT_EQ(planErrorOf(request), tooMany);
    request.frames = FrameRange{0, std::numeric_limits<int64_t>::max()};
    EXPECT_EQ(planErrorOf(request), tooMany);
    request.frames = FrameRange{0, (int64_t(1) << 20) - 1};
    request.sweeps = {Sweep{"theta", 0, 1, 1u << 20}};
    EXPECT_EQ(FramePlan(request, kNames).count(), std::size_t(1) << 40);
    request.sweeps.push_back(Sweep{"phi", 0, 1, 2});
    EXPECT_EQ(planErrorOf(request), tooMany);
    request.frames.reset();
    request.sweeps = {Sweep{"theta", 0, 1, 4294967295u}, Sweep{"phi", 0, 1, 4294967295u},
                      Sweep{"psi", 0, 1, 4294967295u}};
    EXPECT_EQ(planErrorOf(request), tooMany);
}

TEST(BatchParams, notWithFramesOrSweeps) {
    BatchRequest request;
    request.params = "p.jsonl";
    request.frames = FrameRange{0, 1};
    EXPECT_EQ(planErrorOf(request), "params: not with frames or sweeps");
    request.frames.reset();
    request.sweeps = {Sweep{"theta", 0, 1, 2}};
    EXPECT_EQ(planErrorOf(request), "params: not with frames or sweeps");
}

TEST(BatchParams, oneFramePerLineInTheOrderWritten) {
    const test::TempDir dir;
    BatchRequest request;
    request.time = 2.0f;
    request.params = dir.write("p.jsonl",
                               "{\"theta\": 30}\n"
                               "\n"
                               "  \t \r\n"
                               "{\"time\": 1.5, \"psi\": -2, \"theta\": 0.25}\r\n"
                               "{}");  // the last line needs no newline
    const FramePlan plan(request, kNames);
    ASSERT_EQ(plan.count(), 3u);
    EXPECT_EQ(plan.frame(0).time, 2.0f);
    EXPECT_EQ(plan.frame(0).values, (Values{{"theta", 30.0f}}));
    EXPECT_EQ(plan.frame(1).index, 1u);
    EXPECT_EQ(plan.frame(1).time, 1.5f);
    EXPECT_EQ(plan.frame(1).values, (Values{{"psi", -2.0f}, {"theta", 0.25f}}));  // not sorted
    EXPECT_EQ(plan.frame(2).index, 2u);
    EXPECT_TRUE(plan.frame(2).values.empty());
}

std::string paramsErrorOf(const std::string& secondLine) {
    const test::TempDir dir;
    BatchRequest request;
    request.params = dir.write("p.jsonl", "{\"theta\": 1}\n\n" + secondLine + "\n");
    const std::string error = planErrorOf(request);
    const std::string where = request.params.string() + ":3: ";
    return error.starts_with(where) ? error.substr(where.size()) : "(not at FILE:3) " + error;
}

TEST(BatchParams, badLinesAreRefusedAtFileAndLine) {
    EXPECT_EQ(paramsErrorOf("[1]"), "expected a JSON object");
    EXPECT_EQ(paramsErrorOf("7"), "expected a JSON object");
    EXPECT_EQ(paramsErrorOf("{\"theta\": \"x\"}"), "\"theta\" must be a finite number, not \"x\"");
    EXPECT_EQ(paramsErrorOf("{\"theta\": 1e39}"), "\"theta\" is out of range (at most 3.4e38 in magnitude), got 1e+39");
    EXPECT_EQ(paramsErrorOf("{\"time\": -1e39}"), "\"time\" is out of range (at most 3.4e38 in magnitude), got -1e+39");
    EXPECT_EQ(paramsErrorOf("{\"time\": null}"), "\"time\" must be a finite number, not null");
    EXPECT_EQ(paramsErrorOf("{\"theta\": {\"a\": 1}}"), "parameter values must be numbers");
    EXPECT_EQ(paramsErrorOf("{\"theta\": [1]}"), "parameter values must be numbers");
    EXPECT_EQ(paramsErrorOf("{\"theta\": 1, \"theta\": 2}"), "\"theta\" is given twice");
    EXPECT_EQ(paramsErrorOf("{\"gamma\": 1}"), "no parameter \"gamma\"; the scene has theta, phi, psi");
    EXPECT_TRUE(paramsErrorOf("{\"theta\": 1").starts_with("not JSON: ")) << paramsErrorOf("{\"theta\": 1");
    EXPECT_TRUE(paramsErrorOf("{\"theta\": 1e400}").starts_with("not JSON: ")) << paramsErrorOf("{\"theta\": 1e400}");
    EXPECT_EQ(paramsErrorOf("{\"theta\": " + std::string(100000, '[')), "parameter values must be numbers");
}

TEST(BatchParams, aFileOfBlankLinesHasNoFrames) {
    const test::TempDir dir;
    BatchRequest request;
    request.params = dir.write("p.jsonl", "\n  \n");
    EXPECT_EQ(planErrorOf(request), request.params.string() + ": no frames (every line is blank)");
}

TEST(BatchParams, theFileIsReadAsAnyInputFile) {
    BatchRequest request;
    request.params = "/nonexistent/p.jsonl";
    EXPECT_THROW(FramePlan(request, kNames), io::InputFileError);
    request.params = "/dev/zero";
    EXPECT_THROW(FramePlan(request, kNames), io::InputFileError);
}

}  // namespace
}  // namespace vkphong::batch
