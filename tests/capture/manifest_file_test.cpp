// ManifestFile: one whole line appended per finished frame; a last line cut short by a
// kill is dropped before appending; --skip-existing knows the frames already listed.
#include "batch/manifest_file.h"

#include "file_text.h"
#include "test_util.h"

#include <gtest/gtest.h>

namespace vkphong::capture {
namespace {

batch::ManifestEntry entry(std::size_t index) {
    return {index, "out/000" + std::to_string(index) + ".png", "{\"theta\":30}", 0.25f, "ab" + std::to_string(index)};
}

std::string line(std::size_t index) {
    return "{\"index\":" + std::to_string(index) + ",\"file\":\"out/000" + std::to_string(index) +
           ".png\",\"parameters\":{\"theta\":30},\"time\":0.25,\"sha256\":\"ab" + std::to_string(index) + "\"}\n";
}

TEST(ManifestFile, appendsOneLinePerFrame) {
    const test::TempDir dir;
    const std::filesystem::path path = dir.path() / "manifest.jsonl";
    {
        ManifestFile manifest(path, RenderOptions{}, false);
        EXPECT_TRUE(manifest.wanted(0));
        manifest.append(entry(0));
        EXPECT_EQ(test::fileText(path), line(0));  // flushed at once: a kill leaves it whole
        EXPECT_FALSE(manifest.wanted(0));
        manifest.append(entry(0));  // listed already: not twice
        manifest.append(entry(1));
    }
    EXPECT_EQ(test::fileText(path), line(0) + line(1));
    {
        ManifestFile manifest(path, RenderOptions{}, false);  // a new run appends
        manifest.append(entry(2));
    }
    EXPECT_EQ(test::fileText(path), line(0) + line(1) + line(2));
}

TEST(ManifestFile, aTornLastLineIsDropped) {
    const test::TempDir dir;
    const std::filesystem::path path = dir.path() / "manifest.jsonl";
    dir.write("manifest.jsonl", line(0) + "{\"index\":1,\"file\":\"out/00");
    {
        ManifestFile manifest(path, RenderOptions{}, false);
        manifest.append(entry(1));
    }
    EXPECT_EQ(test::fileText(path), line(0) + line(1));
}

TEST(ManifestFile, aTornOnlyLineLeavesAnEmptyFile) {
    const test::TempDir dir;
    const std::filesystem::path path = dir.path() / "manifest.jsonl";
    dir.write("manifest.jsonl", "{\"index\":0,");
    { const ManifestFile manifest(path, RenderOptions{}, false); }
    EXPECT_EQ(test::fileText(path), "");
}

TEST(ManifestFile, resumingKnowsTheFramesListed) {
    const test::TempDir dir;
    const std::filesystem::path path = dir.path() / "manifest.jsonl";
    dir.write("manifest.jsonl", line(0) + line(2) + "{\"index\":3");
    ManifestFile manifest(path, RenderOptions{}, true);
    EXPECT_FALSE(manifest.wanted(0));
    EXPECT_TRUE(manifest.wanted(1));
    EXPECT_FALSE(manifest.wanted(2));
    EXPECT_TRUE(manifest.wanted(3));  // its line was cut short
    EXPECT_EQ(manifest.listedSha256(2), std::vector<std::string>{"ab2"});
    EXPECT_TRUE(manifest.listedSha256(1).empty());
    manifest.append(entry(0));  // listed: not again
    manifest.append(entry(3));
    EXPECT_EQ(test::fileText(path), line(0) + line(2) + line(3));
}

TEST(ManifestFile, droppedLinesAreRewrittenAndListedAgain) {
    const test::TempDir dir;
    const std::filesystem::path path = dir.path() / "manifest.jsonl";
    dir.write("manifest.jsonl", line(0) + line(1) + line(2));
    ManifestFile manifest(path, RenderOptions{}, true);
    manifest.dropLines([](const batch::ListedLine& listed) { return listed.index == 1; });
    EXPECT_EQ(test::fileText(path), line(0) + line(2));
    EXPECT_TRUE(manifest.wanted(1));
    manifest.append(entry(1));
    EXPECT_EQ(test::fileText(path), line(0) + line(2) + line(1));
}

TEST(ManifestFile, noPathNoManifest) {
    ManifestFile manifest({}, RenderOptions{}, false);
    EXPECT_FALSE(manifest.wanted(0));
    manifest.append(entry(0));  // nothing to write to, and no error
}

}  // namespace
}  // namespace vkphong::capture
