// Output paths of every subcommand (docs/cli.md, "Output paths"): a regular file is replaced
// atomically, a symlink is followed and stays a link, a device or FIFO is written
// straight through, "-" is standard output, and a bad path fails before any rendering.
#include "cli_fixture.h"

#include <fcntl.h>
#include <sys/sysmacros.h>
#include <sys/stat.h>

namespace vkphong::test {
namespace {

// Without metadata, whose command line names the output: every target gets the same bytes.
const std::vector<std::string> kSmall{"--width", "48", "--height", "32", "--no-metadata"};

class Output : public Cli {
protected:
    RunResult capture(const std::string& out, std::vector<std::string> extra = {}) const {
        std::vector<std::string> args{"capture", kRobot, "-o", out};
        args.insert(args.end(), kSmall.begin(), kSmall.end());
        args.insert(args.end(), extra.begin(), extra.end());
        return vkphong(args);
    }
    // The PNG a plain capture writes to a new regular file: what every target must get.
    std::string reference() const {
        const fs::path ref = dir / "reference.png";
        EXPECT_EQ(capture(ref.string()).status, 0);
        return readBytes(ref);
    }
    // A private copy of /dev/null (1, 3) or /dev/full (1, 7): the same kernel device,
    // so a regression replaces the copy, not the machine's own node.
    fs::path device(const std::string& name, unsigned minor) const {
        const fs::path node = dir / name;
        if (::mknod(node.c_str(), S_IFCHR | 0666, ::makedev(1, minor)) != 0) return {};
        return node;
    }
    static bool isCharDevice(const fs::path& path) {
        struct stat st {};
        return ::lstat(path.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
    }
};

TEST_F(Output, devNullIsWrittenThroughAndStaysADevice) {
    const fs::path null = device("null", 3);
    if (null.empty()) GTEST_SKIP() << "mknod needs root";
    const RunResult r = capture(null.string());
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(isCharDevice(null));
    EXPECT_EQ(readBytes(null), "");
}

TEST_F(Output, devFullFailsWithNoSpaceAndStaysADevice) {
    const fs::path full = device("full", 7);
    if (full.empty()) GTEST_SKIP() << "mknod needs root";
    expectFailure(capture(full.string()), 1, full.string() + ": cannot write: No space left on device");
    EXPECT_TRUE(isCharDevice(full));
}

TEST_F(Output, aSymlinkIsFollowedAndStaysALink) {
    const std::string expected = reference();
    write("elsewhere.png", "old contents");
    fs::create_symlink("elsewhere.png", dir / "out.png");  // relative, as ln -s makes them
    ASSERT_EQ(capture((dir / "out.png").string()).status, 0);
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir / "out.png")));
    EXPECT_EQ(fs::read_symlink(dir / "out.png"), "elsewhere.png");
    EXPECT_EQ(readBytes(dir / "elsewhere.png"), expected);
    EXPECT_EQ(filesInDir(), 3u);  // reference, the link, its target: no temporary left
}

TEST_F(Output, aDanglingSymlinkCreatesItsTarget) {
    const std::string expected = reference();
    fs::create_symlink(dir / "new.png", dir / "link.png");
    ASSERT_EQ(capture((dir / "link.png").string()).status, 0);
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir / "link.png")));
    EXPECT_EQ(readBytes(dir / "new.png"), expected);
}

TEST_F(Output, aFifoIsWrittenThroughToItsReader) {
    const std::string expected = reference();
    const fs::path fifo = dir / "pipe";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    // The read end is open before the capture starts (so its open does not block) and
    // the small PNG fits the pipe's buffer, so no thread is needed to drain it.
    const int fd = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
    ASSERT_GE(fd, 0);
    EXPECT_EQ(capture(fifo.string()).status, 0);
    std::string received(1 << 16, '\0');
    const ssize_t n = ::read(fd, received.data(), received.size());
    ::close(fd);
    EXPECT_EQ(received.substr(0, n > 0 ? std::size_t(n) : 0), expected);
    struct stat st {};
    ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode));
}

TEST_F(Output, dashWritesThePngToStandardOutput) {
    const std::string expected = reference();
    const RunResult r = capture("-");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, expected);
    EXPECT_FALSE(fs::exists(dir / "-"));
    EXPECT_FALSE(fs::exists("-"));
}

TEST_F(Output, aRegularFileIsReplacedKeepingItsPermissions) {
    const std::string expected = reference();
    const fs::path out = write("out.png", "old");
    fs::permissions(out, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    ASSERT_EQ(capture(out.string()).status, 0);
    EXPECT_EQ(readBytes(out), expected);
    EXPECT_EQ(fs::status(out).permissions(), fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

TEST_F(Output, aMissingFolderFailsBeforeRenderingNamingTheGivenPath) {
    // --timings prints a line per phase: none may appear before the error.
    const std::string out = (dir / "nonexistent" / "x.png").string();
    const RunResult r = vkphong({"capture", kRobot, "-o", out, "--width", "8192", "--height", "8192", "--timings"});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, "vkphong: error: " + out + ": cannot write: folder " + (dir / "nonexistent").string() +
                         ": No such file or directory\n");
    EXPECT_EQ(filesInDir(), 0u);
}

// Issue 17 item 13: the temporary file beside the target was ".NAME.tmp-XXXXXX", too
// long for a legal name of more than 243 bytes, so the capture failed after rendering.
TEST_F(Output, theLongestLegalNamesAreWritten) {
    const std::string expected = reference();
    for (const std::size_t length : {248u, 255u}) {
        const fs::path out = dir / (std::string(length - 4, 'n') + ".png");
        const RunResult r = capture(out.string());
        EXPECT_EQ(r.status, 0) << length << ": " << r.err;
        EXPECT_EQ(readBytes(out), expected) << length;
    }
    EXPECT_EQ(filesInDir(), 3u);  // reference and the two: no temporary left
}

TEST_F(Output, aFolderAsOutputIsBadUsage) {
    expectFailure(capture(dir.string()), 2, dir.string() + ": is a folder, not a file");
}

TEST_F(Output, theSceneItselfIsNotOverwritten) {
    const fs::path scene = write("scene.json", readBytes(kRobot));
    const RunResult r = vkphong({"capture", scene.string(), "-o", scene.string()});
    expectFailure(r, 2, scene.string() + ": is an input of this command");
    EXPECT_EQ(readBytes(scene), readBytes(kRobot));
}

TEST_F(Output, viewChecksTheScreenshotPathBeforeOpeningAWindow) {
    // No DISPLAY here: a window would fail with "no display"; the path is checked first.
    const std::string out = (dir / "nonexistent" / "x.png").string();
    const RunResult r = vkphong({"view", kRobot, "--screenshot", out, "--frames", "1"}, {"DISPLAY="});
    expectFailure(r, 1, out + ": cannot write: folder ");
}

TEST_F(Output, viewRefusesToOverwriteItsScene) {
    const fs::path scene = write("scene.json", readBytes(kRobot));
    const RunResult r = vkphong({"view", scene.string(), "--screenshot", scene.string()}, {"DISPLAY="});
    expectFailure(r, 2, "is an input of this command");
}

// Device memory that runs out is named by what it was for (issue 17, item 12), not as a
// raw vkAllocateMemory call. 16384 x 16384 at 4 samples needs 4 GiB for the multisampled
// colour image alone, over a 3 GB address-space limit (lavapipe's device memory is the
// process's); without the validation layer, which refuses the size before the driver.
TEST_F(Output, anAllocationThatRunsOutNamesWhatItWasFor) {
#ifdef __SANITIZE_ADDRESS__
    GTEST_SKIP() << "ASan reserves more address space than the limit allows";
#endif
    const char* other = std::getenv("VKPHONG_TEST_BINARY");
    const std::string binary = other && *other ? other : VKPHONG_BINARY;
    const RunResult r = runCommand("/bin/sh",
                                   {"-c", "ulimit -v 3000000; VKPHONG_VALIDATION=0 exec \"$0\" capture \"$1\" -o \"$2\" "
                                          "--width 16384 --height 16384 --samples 4",
                                    binary, kRobot, (dir / "big.png").string()});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, "vkphong: error: the multisampled colour image (16384 x 16384): out of device memory\n");
    EXPECT_FALSE(fs::exists(dir / "big.png"));
}

}  // namespace
}  // namespace vkphong::test
