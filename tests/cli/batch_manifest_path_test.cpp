// Issue 17 item 5: a batch's --manifest is read back to resume, so it must be a regular
// file or a new path. A FIFO made the run block forever before the first frame; it, a
// device and a folder are refused up front: exit status 2, nothing rendered.
#include "batch_fixture.h"

#include <fcntl.h>
#include <sys/stat.h>

namespace vkphong::test {
namespace {

class BatchManifestPath : public Batch {
protected:
    RunResult batchWithManifest(const fs::path& manifest) const {
        return capture(kRobot, {"--sweep", "theta=0:10:2", "-o", (dir / "f%d.png").string(), "--manifest",
                                manifest.string()});
    }
};

TEST_F(BatchManifestPath, aFifoIsRefusedWithoutWaitingForAReader) {
    const fs::path fifo = dir / "manifest.jsonl";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    // A reader is there, so a build that opens the FIFO goes on instead of hanging the test.
    const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
    ASSERT_GE(reader, 0);
    const RunResult r = batchWithManifest(fifo);
    ::close(reader);
    expectFailure(r, 2, "--manifest " + fifo.string() + ": is a FIFO; it must be a regular file or a new path");
    EXPECT_EQ(pngsIn(dir, {"manifest.jsonl"}), std::set<std::string>{});
}

TEST_F(BatchManifestPath, aDeviceOrAFolderIsRefused) {
    expectFailure(batchWithManifest("/dev/null"), 2, "--manifest /dev/null: is a character device");
    expectFailure(batchWithManifest(dir), 2, "--manifest " + dir.string() + ": is a folder");
    EXPECT_EQ(filesInDir(), 0u);
}

TEST_F(BatchManifestPath, aSymlinkToANewFileIsANewPath) {
    fs::create_symlink("listed.jsonl", dir / "manifest.jsonl");
    const RunResult r = batchWithManifest(dir / "manifest.jsonl");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(manifest(dir / "listed.jsonl").size(), 2u);
}

}  // namespace
}  // namespace vkphong::test
