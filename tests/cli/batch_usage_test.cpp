// A batch asked for wrongly is refused before anything is rendered: exit status 2, one
// message naming the option, nothing written.
#include "batch_fixture.h"

namespace vkphong::test {
namespace {

using BatchCaptureUsage = Batch;

std::string binary() {
    const char* other = std::getenv("VKPHONG_TEST_BINARY");
    return other && *other ? other : VKPHONG_BINARY;
}

struct Case {
    std::vector<std::string> args;
    std::string needle;
};

TEST_F(BatchCaptureUsage, eachMisuseIsRefusedWithItsOptionAndNothingWritten) {
    const std::string out = (dir / "%04d.png").string();
    const std::vector<Case> cases{
        {{"--sweep", "theta=0:90:3", "-o", (dir / "plain.png").string()}, "%d"},
        {{"--sweep", "theta=0:90:3", "-o", (dir / "%d-%d.png").string()}, "--output"},
        {{"--sweep", "theta=0:90:3", "-o", (dir / "%s.png").string()}, "--output"},
        {{"--sweep", "gamma=0:90:3", "-o", out}, "theta"},  // lists the scene's parameters
        {{"--sweep", "theta=0:90", "-o", out}, "--sweep"},
        {{"--sweep", "theta=0:90:0", "-o", out}, "--sweep"},
        {{"--frames", "5:2", "-o", out}, "--frames"},
        {{"--frames", "0:2", "--time", "1", "-o", out}, "--time"},
        {{"--fps", "30", "--sweep", "theta=0:1:2", "-o", out}, "--fps"},
        {{"--manifest", (dir / "m.jsonl").string(), "-o", (dir / "a.png").string()}, "--manifest"},
        {{"--skip-existing", "-o", (dir / "a.png").string()}, "--skip-existing"},
        {{"--sweep", "theta=0:1:2", "--shard", "2/2", "-o", out}, "--shard"},
        {{"--sweep", "theta=0:1:2", "--shard", "0/2", "--shard-count", "2", "-o", out}, "--shard-count"},
        {{"--sweep", "theta=0:1:2", "--progress", "loud", "-o", out}, "--progress"},
        {{"--sweep", "theta=0:1:2", "--ref", kRobot, "-o", out}, "--ref"},
        {{"--sweep", "theta=0:1:2", "--skip-existing", "-o", "-"}, "--skip-existing"},
        {{"--params", (dir / "missing.jsonl").string(), "-o", out}, "missing.jsonl"},
        {{"--params", kRobot, "--sweep", "theta=0:1:2", "-o", out}, "--params"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.args[0] + " " + c.args[1]);
        expectFailure(capture(kRobot, c.args), 2, c.needle);
        EXPECT_EQ(filesInDir(), 0u);
    }
}

TEST_F(BatchCaptureUsage, aBadParamsLineIsRefusedWithItsLineNumber) {
    const fs::path params = write("p.jsonl", "{\"theta\": 1}\n{\"theta\": \"x\"}\n");
    expectFailure(capture(kRobot, {"--params", params.string(), "-o", (dir / "%d.png").string()}), 2, "p.jsonl:2");
    EXPECT_EQ(filesInDir(), 1u);  // the params file alone
}

// Messages that name the real problem in a line (issue 17): no 300-digit DBL_MAX, no
// "--fps 0" for a value that was not 0, "out of range" for a count too large.
TEST_F(BatchCaptureUsage, anFpsOutOfRangeNamesTheRangeInAFewDigits) {
    const std::string out = (dir / "%04d.png").string();
    for (const std::string fps : {"0", "1e-300", "-24", "inf", "2e6"}) {
        const RunResult r = capture(kRobot, {"--frames", "0:1", "--fps", fps, "-o", out});
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(r.err, "vkphong: error: --fps: " + fps + " is not in range 0.001 to 1000000 (see vkphong --help)\n");
    }
    expectFailure(capture(kRobot, {"--frames", "0:1", "--fps", "nan", "-o", out}), 2, "--fps: nan is not a number");
    EXPECT_EQ(filesInDir(), 0u);
}

TEST_F(BatchCaptureUsage, aSweepCountTooLargeIsOutOfRangeWithTheLimit) {
    const RunResult r = capture(kRobot, {"--sweep", "theta=0:1:4294967296", "-o", (dir / "%04d.png").string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "vkphong: error: --sweep theta=0:1:4294967296: COUNT \"4294967296\" is out of range: at most "
                     "4294967295\n");
}

// A manifest that cannot be written says why, in the system's words: here the file-size
// limit (ulimit -f; SIGXFSZ ignored, so write() fails with EFBIG), as a full disk fails
// with ENOSPC. The manifest already holds 200 KiB of lines, the frames are far smaller.
TEST_F(BatchCaptureUsage, aManifestThatCannotBeWrittenGivesTheSystemsReason) {
    const fs::path manifest = dir / "m.jsonl";
    std::string filler;
    while (filler.size() < 204800) filler += std::string(99, ' ') + "\n";
    filler.resize(204800);
    filler.back() = '\n';
    write("m.jsonl", filler);
    std::vector<std::string> args{"capture", kRobot, "--sweep", "theta=0:1:2", "-o", (dir / "%d.png").string(),
                                  "--manifest", manifest.string()};
    args.insert(args.end(), kSmall.begin(), kSmall.end());
    std::string command = "ulimit -f 400; trap '' XFSZ; exec \"$0\" \"$@\"";
    std::vector<std::string> shell{"-c", command, binary()};
    shell.insert(shell.end(), args.begin(), args.end());
    const RunResult r = runCommand("/bin/sh", shell);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, "vkphong: error: " + manifest.string() + ": cannot append to the manifest: File too large\n");
}

}  // namespace
}  // namespace vkphong::test
