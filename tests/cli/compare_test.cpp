// `vkphong compare` and `capture --ref` (docs/cli.md, "Additions"): exit 0 when the fraction
// of pixels in which any channel differs by more than T is at most F, 3 when it is more
// (with the figures on stderr), 2 on bad input; --diff and --ref's heat maps.
#include "cli_fixture.h"
#include "png_chunks.h"
#include "png_compare.h"

#include <stb_image_write.h>

namespace vkphong::test {
namespace {

class Compare : public Cli {
protected:
    // A 10 x 10 grey PNG written by stb (not by vkphong), with the first `changed`
    // pixels' red raised by `by`.
    fs::path synthetic(const std::string& name, int changed = 0, int by = 0, int width = 10) const {
        std::vector<uint8_t> rgba(std::size_t(width) * 10 * 4, 120);
        for (std::size_t i = 3; i < rgba.size(); i += 4) rgba[i] = 255;
        for (int p = 0; p < changed; ++p) rgba[std::size_t(p) * 4] = uint8_t(120 + by);
        const fs::path path = dir / name;
        EXPECT_NE(stbi_write_png(path.c_str(), width, 10, 4, rgba.data(), width * 4), 0);
        return path;
    }
    RunResult compare(const fs::path& a, const fs::path& b, std::vector<std::string> extra = {}) const {
        std::vector<std::string> args{"compare", a.string(), b.string()};
        args.insert(args.end(), extra.begin(), extra.end());
        return vkphong(args);
    }
    RunResult capture(const fs::path& out, std::vector<std::string> extra = {}) const {
        std::vector<std::string> args{"capture", kRobot, "-o", out.string(), "--width", "64", "--height", "48"};
        args.insert(args.end(), extra.begin(), extra.end());
        return vkphong(args);
    }
    static bool contains(const std::string& text, const std::string& needle) {
        return text.find(needle) != std::string::npos;
    }
};

TEST_F(Compare, identicalPixelsAgreeWhateverTheMetadata) {
    ASSERT_EQ(capture(dir / "a.png").status, 0);
    ASSERT_EQ(capture(dir / "b.png", {"--no-metadata"}).status, 0);
    const RunResult r = compare(dir / "a.png", dir / "b.png");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_TRUE(contains(r.out, "agree")) << r.out;
}

TEST_F(Compare, differentPosesDifferWithTheFiguresOnStderr) {
    ASSERT_EQ(capture(dir / "a.png").status, 0);
    ASSERT_EQ(capture(dir / "b.png", {"--set", "theta=120"}).status, 0);
    const RunResult r = compare(dir / "a.png", dir / "b.png");
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_TRUE(contains(r.err, "differ")) << r.err;
    EXPECT_TRUE(contains(r.err, "mean difference ")) << r.err;
    EXPECT_TRUE(contains(r.err, "max difference ")) << r.err;
    EXPECT_TRUE(contains(r.err, "fraction ")) << r.err;
}

TEST_F(Compare, theFiguresAreTheRulesClosedForm) {
    // 3 of 100 pixels differ by 5 in one channel: fraction 0.03, mean 15/100, max 5.
    const RunResult r = compare(synthetic("a.png"), synthetic("b.png", 3, 5));
    EXPECT_EQ(r.status, 3);
    EXPECT_TRUE(contains(r.err, "3 of 100 pixels (fraction 0.03) differ by more than 0")) << r.err;
    EXPECT_TRUE(contains(r.err, "mean difference 0.1500, max difference 5")) << r.err;
}

TEST_F(Compare, aDifferenceOfExactlyTheTolerancePassesAndOneMoreFails) {
    const fs::path a = synthetic("a.png"), b = synthetic("b.png", 3, 5);
    EXPECT_EQ(compare(a, b, {"--tolerance", "5"}).status, 0);
    EXPECT_EQ(compare(a, b, {"--tolerance", "4"}).status, 3);
}

TEST_F(Compare, aFractionOfExactlyTheMaximumPassesAndMoreFails) {
    const fs::path a = synthetic("a.png"), b = synthetic("b.png", 3, 5);
    EXPECT_EQ(compare(a, b, {"--max-fraction", "0.03"}).status, 0);
    EXPECT_EQ(compare(a, b, {"--max-fraction", "0.02"}).status, 3);
    EXPECT_EQ(compare(a, synthetic("c.png", 4, 5), {"--max-fraction", "0.03"}).status, 3);
    EXPECT_EQ(compare(a, synthetic("d.png", 4, 5), {"--tolerance", "4", "--max-fraction", "0.04"}).status, 0);
}

TEST_F(Compare, badInputIsStatusTwoNamingTheFile) {
    const fs::path a = synthetic("a.png");
    expectFailure(compare(a, dir / "missing.png"), 2, "missing.png");
    expectFailure(compare(write("scene.png", "not a png at all"), a), 2, "scene.png: not a PNG file");
    expectFailure(compare(a, synthetic("wide.png", 0, 0, 12)), 2,
                  "wide.png: the images differ in size: 12 x 10, but " + a.string() + " is 10 x 10");
    expectFailure(compare(a, a, {"--tolerance", "256"}), 2, "--tolerance");
    expectFailure(compare(a, a, {"--max-fraction", "1.5"}), 2, "--max-fraction");
}

TEST_F(Compare, theDiffIsAPngOfTheSizeBlackWhereEqual) {
    const fs::path diff = dir / "diff.png";
    EXPECT_EQ(compare(synthetic("a.png"), synthetic("b.png", 3, 1), {"--diff", diff.string()}).status, 3);
    const Image image = readPng(diff.string());
    ASSERT_EQ(image.width, 10);
    ASSERT_EQ(image.height, 10);
    for (int p = 0; p < 100; ++p) {
        const int x = p % 10, y = p / 10;
        const int sum = image.channel(x, y, 0) + image.channel(x, y, 1) + image.channel(x, y, 2);
        if (p < 3)
            EXPECT_GT(sum, 0) << p;
        else
            EXPECT_EQ(sum, 0) << p;
        EXPECT_EQ(image.channel(x, y, 3), 255);
    }
    EXPECT_EQ(filesInDir(), 3u);  // a, b, diff: no temporary left
}

TEST_F(Compare, theDiffOfAgreeingImagesIsAllBlack) {
    const fs::path diff = dir / "diff.png";
    EXPECT_EQ(compare(synthetic("a.png"), synthetic("b.png"), {"--diff", diff.string()}).status, 0);
    EXPECT_EQ(drawnBox(readPng(diff.string())).pixels, 0);
}

TEST_F(Compare, aDiffOnStdoutIsThePngAloneWithTheVerdictOnStderr) {
    const RunResult r = compare(synthetic("a.png"), synthetic("b.png"), {"--diff", "-"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.rfind("\x89PNG\r\n\x1a\n", 0), 0u);
    EXPECT_TRUE(contains(r.err, "agree")) << r.err;
}

TEST_F(Compare, theDiffMayNotOverwriteAnInput) {
    const fs::path a = synthetic("a.png"), b = synthetic("b.png", 3, 5);
    const std::string before = readBytes(b);
    expectFailure(compare(a, b, {"--diff", b.string()}), 2, "is an input of this command");
    EXPECT_EQ(readBytes(b), before);
}

TEST_F(Compare, captureRefAgreesWithItsOwnEarlierOutput) {
    ASSERT_EQ(capture(dir / "ref.png", {"--no-metadata"}).status, 0);
    const RunResult r = capture(dir / "out.png", {"--ref", (dir / "ref.png").string()});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "out.png"));
    EXPECT_FALSE(fs::exists(dir / "out-diff.png"));
    EXPECT_EQ(compare(dir / "out.png", dir / "ref.png").status, 0);
}

TEST_F(Compare, captureRefOfAnotherPoseIsStatusThreeWithTheDiffBesideTheOutput) {
    ASSERT_EQ(capture(dir / "ref.png").status, 0);
    const RunResult r = capture(dir / "pose.png", {"--set", "theta=120", "--ref", (dir / "ref.png").string()});
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_TRUE(contains(r.err, "mean difference ")) << r.err;
    EXPECT_TRUE(contains(r.err, "max difference ")) << r.err;
    EXPECT_TRUE(contains(r.err, "pose-diff.png")) << r.err;
    EXPECT_TRUE(fs::exists(dir / "pose.png"));  // the output is written as usual
    const Image diff = readPng((dir / "pose-diff.png").string());
    EXPECT_EQ(diff.width, 64);
    EXPECT_EQ(diff.height, 48);
    // The heat map is black exactly where the two captures agree.
    const Difference changed = test::compare(readPng((dir / "pose.png").string()), readPng((dir / "ref.png").string()), 0);
    EXPECT_GT(changed.pixels, 0);
    EXPECT_EQ(drawnBox(diff).pixels, changed.pixels);
    // A rule loose enough lets the same pose pass.
    EXPECT_EQ(capture(dir / "loose.png", {"--set", "theta=120", "--ref", (dir / "ref.png").string(),
                                          "--max-fraction", "1"})
                  .status,
              0);
    EXPECT_FALSE(fs::exists(dir / "loose-diff.png"));
}

TEST_F(Compare, captureRefIsCheckedBeforeRendering) {
    expectFailure(capture(dir / "out.png", {"--ref", (dir / "missing.png").string()}), 2, "missing.png");
    expectFailure(capture(dir / "out.png", {"--ref", synthetic("small.png").string()}), 2,
                  "small.png: the images differ in size: 10 x 10");
    expectFailure(capture(dir / "out.png", {"--tolerance", "3"}), 2, "--ref");
    EXPECT_FALSE(fs::exists(dir / "out.png"));
    EXPECT_FALSE(fs::exists(dir / "out-diff.png"));
}

TEST_F(Compare, aNanOrOutOfRangeMaxFractionIsStatusTwoNotADifference) {
    const fs::path a = synthetic("a.png");
    // NaN compares false with every bound: it passed CLI11's range check and made equal
    // images "differ".
    for (const std::string nan : {"nan", "NaN", "-nan"}) {
        const RunResult r = compare(a, a, {"--max-fraction", nan});
        EXPECT_EQ(r.status, 2) << nan;
        EXPECT_EQ(r.err, "vkphong: error: --max-fraction: " + nan + " is not a number (see vkphong --help)\n");
    }
    for (const std::string out : {"inf", "-0.5", "1.0000001", "1e400"}) {
        const RunResult r = compare(a, a, {"--max-fraction", out});
        EXPECT_EQ(r.status, 2) << out;
        EXPECT_EQ(r.err, "vkphong: error: --max-fraction: " + out + " is not in range 0 to 1 (see vkphong --help)\n");
    }
    EXPECT_EQ(compare(a, a, {"--max-fraction", "0"}).status, 0);
    EXPECT_EQ(compare(a, a, {"--max-fraction", "1"}).status, 0);
}

TEST_F(Compare, captureRefWithANanMaxFractionRendersAndWritesNothing) {
    ASSERT_EQ(capture(dir / "ref.png").status, 0);
    const RunResult r = capture(dir / "out.png", {"--ref", (dir / "ref.png").string(), "--max-fraction", "nan"});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err, "vkphong: error: --max-fraction: nan is not a number (see vkphong --help)\n");
    EXPECT_FALSE(fs::exists(dir / "out.png"));
    EXPECT_FALSE(fs::exists(dir / "out-diff.png"));
}

// A PNG whose IHDR says `width` x `height`, with one row of image data: a header that
// promises more than the file holds, as a hostile file would.
std::string headerOnlyPng(uint32_t width, uint32_t height) {
    std::string ihdr = bigEndian(width) + bigEndian(height) + std::string("\x08\x06\x00\x00\x00", 5);
    return pngOf({{"IHDR", ihdr}, {"IDAT", zlibStored(std::string(5, '\0'))}, {"IEND", ""}});
}

// libpng and every viewer ignore bytes after IEND; so do compare and info (only
// --skip-existing asks for nothing after it: that is what vkphong writes).
TEST_F(Compare, bytesAfterIendAreIgnoredAsLibpngIgnoresThem) {
    const fs::path a = synthetic("a.png"), b = dir / "b.png";
    std::ofstream(b, std::ios::binary) << readBytes(a) << "trailing bytes";
    const RunResult r = compare(a, b);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(vkphong({"info", b.string()}).status, 0);
}

TEST_F(Compare, aPngOverTheSideLimitIsSaidToBeSoNotInvalidIhdr) {
    const fs::path wide = write("wide.png", headerOnlyPng(60000, 10)), a = synthetic("a.png");
    const std::string message = wide.string() + ": 60000 x 10 pixels: over the 16384-pixel limit of a side";
    expectFailure(compare(a, wide), 2, message);
    expectFailure(compare(wide, a), 2, message);
    expectFailure(vkphong({"info", wide.string()}), 2, message);
    expectFailure(compare(a, write("tall.png", headerOnlyPng(10, 16385))), 2, "10 x 16385 pixels: over the 16384");
}

TEST_F(Compare, sizesAreComparedFromTheHeadersBeforeEitherImageIsDecoded) {
    // 16384 x 16384 would decode to 1 GiB; the header alone says the sizes differ.
    const fs::path big = write("big.png", headerOnlyPng(16384, 16384)), a = synthetic("a.png");
    const RunResult r = compare(a, big);
    expectFailure(r, 2, big.string() + ": the images differ in size: 16384 x 16384, but " + a.string() + " is 10 x 10");
    expectFailure(capture(dir / "out.png", {"--ref", big.string()}), 2,
                  big.string() + ": the images differ in size: 16384 x 16384, but the capture");
}

}  // namespace
}  // namespace vkphong::test
