// BatchProgress: the words --progress takes, and the exact lines each style prints on
// stderr. Skipped frames count in done/total but not in frames/s, so the figures that
// depend on the clock are 0 here, and only the summary's seconds vary.
#include "batch/batch_progress.h"

#include "capture/errors.h"

#include <gtest/gtest.h>

namespace vkphong::capture {
namespace {

using Style = BatchProgress::Style;

TEST(BatchProgress, styleWords) {
    EXPECT_EQ(BatchProgress::styleOption("auto", true), Style::Bar);
    EXPECT_EQ(BatchProgress::styleOption("auto", false), Style::None);
    EXPECT_EQ(BatchProgress::styleOption("bar", false), Style::Bar);
    EXPECT_EQ(BatchProgress::styleOption("jsonl", true), Style::Jsonl);
    EXPECT_EQ(BatchProgress::styleOption("none", true), Style::None);
    try {
        BatchProgress::styleOption("Bar", true);
        ADD_FAILURE() << "no UsageError";
    } catch (const UsageError& e) {
        EXPECT_STREQ(e.what(), "progress Bar: expected auto, bar, jsonl or none");
    }
}

// The summary's "in S s" with S replaced by "S": the only figure the clock decides.
std::string withoutSeconds(std::string text) {
    const std::size_t in = text.find(" in "), s = text.find(" s,", in);
    if (in == std::string::npos || s == std::string::npos) return text;
    return text.substr(0, in + 4).append("S").append(text, s, std::string::npos);
}

TEST(BatchProgress, barRedrawsOneLine) {
    BatchProgress progress(Style::Bar, 3);
    testing::internal::CaptureStderr();
    progress.finished(0, "out/0.png", true);
    progress.finished(1, "out/1.png", true);
    const std::string bar = testing::internal::GetCapturedStderr();
    EXPECT_EQ(bar, "\r[##########                    ] 1/3  0.0 frames/s  0 s left "
                   "\r[####################          ] 2/3  0.0 frames/s  0 s left ");
    testing::internal::CaptureStderr();
    progress.summary(true);  // a line of its own, after the unfinished bar
    EXPECT_EQ(withoutSeconds(testing::internal::GetCapturedStderr()),
              "\nvkphong: 2 of 3 frames (2 skipped) in S s, 0.0 frames/s; interrupted\n");
}

TEST(BatchProgress, theLastFrameEndsTheBarsLine) {
    BatchProgress progress(Style::Bar, 1);
    testing::internal::CaptureStderr();
    progress.finished(0, "a.png", true);
    progress.summary(false);
    EXPECT_EQ(withoutSeconds(testing::internal::GetCapturedStderr()),
              "\r[##############################] 1/1  0.0 frames/s  0 s left \n"
              "vkphong: 1 of 1 frames (1 skipped) in S s, 0.0 frames/s\n");
}

TEST(BatchProgress, jsonlWritesALinePerFrameAndASummary) {
    BatchProgress progress(Style::Jsonl, 2);
    testing::internal::CaptureStderr();
    progress.finished(7, "out/0007.png", true);
    const std::string line = testing::internal::GetCapturedStderr();
    EXPECT_EQ(line, "{\"index\":7,\"file\":\"out/0007.png\",\"skipped\":true,\"done\":1,\"total\":2,\"fps\":0.0}\n");
    testing::internal::CaptureStderr();
    progress.summary(false);
    const std::string summary = testing::internal::GetCapturedStderr();
    const std::size_t seconds = summary.find(",\"seconds\":");
    ASSERT_NE(seconds, std::string::npos);
    EXPECT_EQ(summary.substr(0, seconds), "{\"summary\":true,\"done\":1,\"total\":2,\"skipped\":1");
    EXPECT_EQ(summary.substr(summary.find(",\"fps\":")), ",\"fps\":0.0,\"interrupted\":false}\n");
}

TEST(BatchProgress, noneSaysNothing) {
    BatchProgress progress(Style::None, 2);
    testing::internal::CaptureStderr();
    progress.finished(0, "a.png", true);
    progress.finished(1, "b.png", false);
    progress.summary(false);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace vkphong::capture
