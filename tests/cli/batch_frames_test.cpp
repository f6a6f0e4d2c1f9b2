// A batch's frames, their numbering and order, and each frame equal to the single
// capture with the same --set values and time (docs/cli.md, "Additions").
#include "batch_fixture.h"

namespace vkphong::test {
namespace {

using BatchCapture = Batch;

// theta = -90 + 36 k (6 values), phi in {0, 60}: the last sweep varies fastest.
TEST_F(BatchCapture, eachFrameOfATwelveFrameSweepEqualsItsSingleCapture) {
    const RunResult r = capture(kRobot, {"--sweep", "theta=-90:90:6", "--sweep", "phi=0:60:2", "-o",
                                         (dir / "%04d.png").string(), "--manifest", (dir / "m.jsonl").string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(pngsIn(dir, {"m.jsonl"}).size(), 12u);
    const std::vector<nlohmann::json> lines = manifest(dir / "m.jsonl");
    ASSERT_EQ(lines.size(), 12u);
    for (int index = 0; index < 12; ++index) {
        const double theta = -90.0 + 36.0 * (index / 2), phi = 60.0 * (index % 2);
        char name[16];
        std::snprintf(name, sizeof name, "%04d.png", index);
        expectEqualsSingle(dir / name, kRobot, {"theta=" + exact(theta), "phi=" + exact(phi)});
        const auto line = std::find_if(lines.begin(), lines.end(), [&](const auto& l) { return l["index"] == index; });
        ASSERT_NE(line, lines.end()) << index;
        EXPECT_EQ((*line)["file"], (dir / name).string());
        EXPECT_FLOAT_EQ((*line)["parameters"]["theta"].get<float>(), float(theta));
        EXPECT_FLOAT_EQ((*line)["parameters"]["phi"].get<float>(), float(phi));
        EXPECT_EQ((*line)["time"], 0);
    }
}

// --frames 3:6 --fps 2: frames 0..3 are animation frames 3..6, at times 1.5, 2, 2.5, 3.
TEST_F(BatchCapture, framesAreTheAnimationAtFrameOverFps) {
    const RunResult r = capture(kAnimated, {"--frames", "3:6", "--fps", "2", "-o", (dir / "f%d.png").string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(pngsIn(dir), (std::set<std::string>{"f0.png", "f1.png", "f2.png", "f3.png"}));
    for (int index = 0; index < 4; ++index)
        expectEqualsSingle(dir / std::string("f").append(std::to_string(index)).append(".png"), kAnimated, {},
                           exact((3 + index) / 2.0));
}

// --frames outermost: frame 2 at t = 1/24 with the sweep's first value.
TEST_F(BatchCapture, framesAreOutermostInTheProductWithASweep) {
    const RunResult r = capture(kAnimated, {"--frames", "0:1", "--sweep", "phi=-30:30:2", "-o",
                                            (dir / "%d.png").string(), "--manifest", (dir / "m.jsonl").string()});
    ASSERT_EQ(r.status, 0) << r.err;
    expectEqualsSingle(dir / "2.png", kAnimated, {"phi=-30"}, exact(1.0 / 24.0));
    expectEqualsSingle(dir / "1.png", kAnimated, {"phi=30"}, "0");
    for (const nlohmann::json& line : manifest(dir / "m.jsonl"))
        EXPECT_FLOAT_EQ(line["time"].get<float>(), line["index"].get<int>() < 2 ? 0.0f : float(1.0 / 24.0));
}

TEST_F(BatchCapture, paramsRendersOneFramePerLineWithItsOwnTime) {
    const fs::path params = write("p.jsonl", "{\"theta\": 45, \"phi\": -20}\n\n{\"time\": 2.5}\n{\"psi\": 10}\n");
    const RunResult r = capture(kAnimated, {"--params", params.string(), "-o", (dir / "p%02d.png").string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(pngsIn(dir, {"p.jsonl"}), (std::set<std::string>{"p00.png", "p01.png", "p02.png"}));
    expectEqualsSingle(dir / "p00.png", kAnimated, {"theta=45", "phi=-20"});
    expectEqualsSingle(dir / "p01.png", kAnimated, {}, "2.5");
    expectEqualsSingle(dir / "p02.png", kAnimated, {"psi=10"});
}

// --set holds for every frame; a swept value is clamped like --set, noted once.
TEST_F(BatchCapture, setAppliesToEveryFrameAndASweptValueIsClampedOnce) {
    const RunResult r = capture(kRobot, {"--set", "psi=20", "--sweep", "phi=100:200:3", "-o", (dir / "%d.png").string()});
    ASSERT_EQ(r.status, 0) << r.err;
    expectEqualsSingle(dir / "2.png", kRobot, {"psi=20", "phi=150"});
    std::size_t notes = 0;
    for (std::size_t at = r.err.find("clamped"); at != std::string::npos; at = r.err.find("clamped", at + 1)) ++notes;
    EXPECT_EQ(notes, 1u) << r.err;
}

// Each frame's provenance is its own: its parameters and time.
TEST_F(BatchCapture, eachFrameCarriesItsOwnParametersAndTime) {
    const RunResult r = capture(kAnimated, {"--frames", "0:1", "--fps", "4", "-o", (dir / "%d.png").string()});
    ASSERT_EQ(r.status, 0) << r.err;
    const RunResult info = vkphong({"info", (dir / "1.png").string()});
    ASSERT_EQ(info.status, 0) << info.err;
    EXPECT_NE(info.out.find("vkphong.time: 0.25\n"), std::string::npos) << info.out;
    EXPECT_NE(info.out.find("--frames 0:1"), std::string::npos) << info.out;
}

// --progress jsonl: a line per finished frame and a summary; auto on a pipe: nothing.
TEST_F(BatchCapture, progressJsonlReportsEachFrameAndAutoIsQuietOffATerminal) {
    const RunResult jsonl = capture(kRobot, {"--sweep", "theta=0:90:4", "-o", (dir / "%d.png").string(), "--progress", "jsonl"});
    ASSERT_EQ(jsonl.status, 0) << jsonl.err;
    std::vector<nlohmann::json> lines;
    std::istringstream in(jsonl.err);
    for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
    ASSERT_EQ(lines.size(), 5u) << jsonl.err;
    std::set<int> indices;
    for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(lines[k]["done"], k + 1);
        EXPECT_EQ(lines[k]["total"], 4);
        EXPECT_EQ(lines[k]["skipped"], false);
        indices.insert(lines[k]["index"].get<int>());
    }
    EXPECT_EQ(indices, (std::set<int>{0, 1, 2, 3}));
    EXPECT_EQ(lines[4]["summary"], true);
    EXPECT_EQ(lines[4]["done"], 4);
    EXPECT_GT(lines[4]["fps"].get<double>(), 0.0);

    const RunResult quiet = capture(kRobot, {"--sweep", "theta=0:90:4", "-o", (dir / "q%d.png").string()});
    ASSERT_EQ(quiet.status, 0) << quiet.err;
    EXPECT_EQ(quiet.err, "");
}

// --progress auto on a terminal (script(1) gives it one): the bar, redrawn in place.
TEST_F(BatchCapture, progressAutoDrawsABarOnATerminal) {
    if (!fs::exists("/usr/bin/script")) GTEST_SKIP() << "script(1) (bsdutils) is not installed";
    const char* other = std::getenv("VKPHONG_TEST_BINARY");
    // script(1) runs without the asan preset's preloads (LeakSanitizer would check script
    // itself); vkphong inside gets them back.
    const char* preload = std::getenv("LD_PRELOAD");
    const std::string command = std::string("LD_PRELOAD='")
                                    .append(preload ? preload : "")
                                    .append("' ")
                                    .append(other && *other ? other : VKPHONG_BINARY)
                                    .append(" capture ")
                                    .append(kRobot)
                                    .append(" --sweep theta=0:90:3 --width 64 --height 48 -o ")
                                    .append((dir / "%d.png").string())
                                    .append(" 2>&1");
    const RunResult r = runCommand("/usr/bin/script", {"-qec", command, "/dev/null"}, {"LD_PRELOAD="});
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("\r[##########"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("] 3/3"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("vkphong: 3 of 3 frames (0 skipped) in "), std::string::npos) << r.out;
}

// Raw RGBA8 frames back to back on stdout, in frame order.
TEST_F(BatchCapture, rawFramesOnStdoutAreTheFramesInOrder) {
    const RunResult raw = capture(kRobot, {"--sweep", "theta=0:90:3", "-o", "-"});
    ASSERT_EQ(raw.status, 0) << raw.err;
    ASSERT_EQ(raw.out.size(), 3u * 64 * 48 * 4);
    const RunResult pngs = capture(kRobot, {"--sweep", "theta=0:90:3", "-o", (dir / "%d.png").string()});
    ASSERT_EQ(pngs.status, 0) << pngs.err;
    for (int k = 0; k < 3; ++k) {
        const Image frame = readPng((dir / (std::to_string(k) + ".png")).string());
        EXPECT_EQ(raw.out.substr(std::size_t(k) * 64 * 48 * 4, 64 * 48 * 4),
                  std::string(frame.rgba.begin(), frame.rgba.end()))
            << "frame " << k;
    }
}

}  // namespace
}  // namespace vkphong::test
