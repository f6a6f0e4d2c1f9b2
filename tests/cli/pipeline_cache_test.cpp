// The pipeline cache on disk as a user meets it (docs/cli.md, "Environment"): a capture
// writes $XDG_CACHE_HOME/vkphong/pipelines-*.bin (or $HOME/.cache/vkphong's), the next
// capture reads it, VKPHONG_PIPELINE_CACHE=0 turns it off, and whatever happens to the
// file or its folder the image and the exit status stay the same, with nothing said.
#include "cli_fixture.h"

namespace vkphong::test {
namespace {

class PipelineCacheCli : public Cli {
protected:
    fs::path cacheHome = dir / "cache";

    // The robot arm captured to `out` with `env`; stderr must stay empty.
    Image capture(const std::string& out, const std::vector<std::string>& env) const {
        const RunResult r = vkphong({"capture", kRobot, "-o", (dir / out).string(), "--width", "64", "--height", "48"},
                                    env);
        EXPECT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.err, "");
        return readPng((dir / out).string());
    }
    std::vector<fs::path> cacheFiles(const fs::path& folder) const {
        std::vector<fs::path> files;
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(folder, ec)) files.push_back(entry.path());
        return files;
    }
    Image uncached() const { return capture("uncached.png", {"VKPHONG_PIPELINE_CACHE=0"}); }
};

TEST_F(PipelineCacheCli, aCaptureWritesItsFileInTheXdgCacheFolderWithTheSamePixels) {
    const Image off = uncached();
    const Image first = capture("first.png", {"XDG_CACHE_HOME=" + cacheHome.string()});
    const std::vector<fs::path> files = cacheFiles(cacheHome / "vkphong");
    ASSERT_EQ(files.size(), 1u);
    EXPECT_EQ(files[0].filename().string().rfind("pipelines-", 0), 0u) << files[0];
    const std::string written = readBytes(files[0]);
    const Image second = capture("second.png", {"XDG_CACHE_HOME=" + cacheHome.string()});
    EXPECT_EQ(readBytes(files[0]), written);
    EXPECT_EQ(first.rgba, off.rgba);
    EXPECT_EQ(second.rgba, off.rgba);
}

TEST_F(PipelineCacheCli, withoutXdgCacheHomeTheFileGoesUnderHome) {
    // (Mesa takes an empty XDG_CACHE_HOME for a folder and says so: its own cache goes elsewhere.)
    capture("out.png",
            {"XDG_CACHE_HOME=", "HOME=" + (dir / "home").string(), "MESA_SHADER_CACHE_DIR=" + cacheHome.string()});
    EXPECT_EQ(cacheFiles(dir / "home" / ".cache" / "vkphong").size(), 1u);
}

TEST_F(PipelineCacheCli, turnedOffNothingIsWritten) {
    capture("out.png", {"XDG_CACHE_HOME=" + cacheHome.string(), "VKPHONG_PIPELINE_CACHE=0"});
    EXPECT_FALSE(fs::exists(cacheHome / "vkphong"));
}

TEST_F(PipelineCacheCli, aDamagedFileOrAnUnwritableFolderChangesNothing) {
    const Image off = uncached();
    capture("first.png", {"XDG_CACHE_HOME=" + cacheHome.string()});
    const fs::path file = cacheFiles(cacheHome / "vkphong").at(0);
    std::ofstream(file, std::ios::binary | std::ios::trunc) << "vkphong-plcache1 and then garbage";
    EXPECT_EQ(capture("damaged.png", {"XDG_CACHE_HOME=" + cacheHome.string()}).rgba, off.rgba);
    // A file where vkphong's folder would be: nothing can be written there, even by root.
    fs::create_directories(dir / "other");
    write("other/vkphong", "not a folder");
    EXPECT_EQ(capture("unwritable.png", {"XDG_CACHE_HOME=" + (dir / "other").string()}).rgba, off.rgba);
    EXPECT_EQ(readBytes(dir / "other" / "vkphong"), "not a folder");
}

TEST_F(PipelineCacheCli, aConfinedCaptureStillCachesItsPipelines) {
    // The cache is vkphong's own file, not an input: --confine does not fence it.
    capture("out.png", {"XDG_CACHE_HOME=" + cacheHome.string(), "VKPHONG_CONFINE=" + kScenes});
    EXPECT_EQ(cacheFiles(cacheHome / "vkphong").size(), 1u);
    capture("again.png", {"XDG_CACHE_HOME=" + cacheHome.string(), "VKPHONG_CONFINE=" + kScenes});
}

}  // namespace
}  // namespace vkphong::test
