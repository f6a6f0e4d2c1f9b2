// What a batch writes: batch::OutputPattern's file names, image::isCompletePng (which
// --skip-existing trusts, so every kind of damage must read as incomplete) and the
// manifest's lines and the indices an existing one lists.
#include "image/complete_png.h"
#include "capture/batch/manifest.h"
#include "capture/batch/output_pattern.h"

#include "batch_error_of.h"
#include "png_chunks.h"
#include "image/png_file.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <zlib.h>

#include <string>
#include <vector>

namespace vkphong::batch {
namespace {

using test::batchErrorOf;

TEST(BatchOutput, theFrameNumberIsFormatted) {
    const OutputPattern padded("out/%04d.png");
    EXPECT_EQ(padded.text(), "out/%04d.png");
    EXPECT_EQ(padded.path(7), "out/0007.png");
    EXPECT_EQ(padded.path(0), "out/0000.png");
    EXPECT_EQ(padded.path(12345), "out/12345.png");  // wider than the width: all digits
    const OutputPattern plain("%d.png");
    EXPECT_EQ(plain.path(0), "0.png");
    EXPECT_EQ(plain.path(123), "123.png");
    EXPECT_EQ(OutputPattern("f%09d").path(42), "f000000042");
    EXPECT_EQ(OutputPattern("f%01d").path(42), "f42");
}

TEST(BatchOutput, doublePercentIsALiteralPercent) {
    EXPECT_EQ(OutputPattern("100%%/f%d%%.png").path(5), "100%/f5%.png");
    EXPECT_EQ(OutputPattern("%%%d").path(5), "%5");
}

TEST(BatchOutput, aPatternNeedsExactlyOneFrameNumber) {
    const auto errorOf = [](const char* text) { return batchErrorOf([&] { OutputPattern{text}; }); };
    const std::string needsOne =
        ": a batch output needs one %d or %0Nd (N 1..9) for the frame number, or - for raw frames";
    for (const char* text : {"out.png", "%%d.png", "-", ""})
        EXPECT_EQ(errorOf(text), std::string("output ").append(text).append(needsOne));
    EXPECT_EQ(errorOf("%d-%d.png"), "output %d-%d.png: a batch output needs one %d or %0Nd, not two");
    for (const char* text : {"frames/%s.png", "%5d.png", "%010d", "%00d", "%0d", "f%", "%ld", "%04x", "%-4d"})
        EXPECT_EQ(errorOf(text),
                  std::string("output ").append(text).append(": only %d or %0Nd (N 1..9) may follow %; %% is a literal %"));
}

// A real PNG of `width` x `height`, written by libpng with tEXt chunks, as a capture
// writes it.
std::string realPng(uint32_t width, uint32_t height) {
    const std::vector<uint8_t> rgba(std::size_t(width) * height * 4, 200);
    const std::vector<image::PngText> text{{"Software", "vkphong test"}};
    const std::vector<uint8_t> bytes = image::encodePng(width, height, rgba, text);
    return {bytes.begin(), bytes.end()};
}

class BatchCompletePng : public ::testing::Test {
protected:
    bool complete(const std::string& bytes, uint32_t width = 5, uint32_t height = 3) const {
        return image::isCompletePng(dir_.write("frame.png", bytes), width, height);
    }
    const test::TempDir dir_;
    const std::string png_ = realPng(5, 3);
};

TEST_F(BatchCompletePng, aPngWrittenWholeIsComplete) {
    EXPECT_TRUE(complete(png_));
}

TEST_F(BatchCompletePng, anotherSizeIsNot) {
    EXPECT_FALSE(complete(png_, 5, 4));
    EXPECT_FALSE(complete(png_, 3, 5));
}

TEST_F(BatchCompletePng, aCutFileIsNot) {
    EXPECT_FALSE(complete(png_.substr(0, png_.size() - 1)));
    EXPECT_FALSE(complete(png_.substr(0, png_.size() - 12)));  // IEND gone whole
    EXPECT_FALSE(complete(png_.substr(0, png_.size() / 2)));
    EXPECT_FALSE(complete(png_.substr(0, 8)));
    EXPECT_FALSE(complete(""));
}

TEST_F(BatchCompletePng, aWrongCrcOrByteIsNot) {
    std::string crc = png_;
    crc.back() = char(crc.back() ^ 1);  // IEND's CRC
    EXPECT_FALSE(complete(crc));
    std::string data = png_;
    data[png_.size() - 20] = char(data[png_.size() - 20] ^ 0x40);  // inside IDAT (or its CRC)
    EXPECT_FALSE(complete(data));
    std::string ihdr = png_;
    ihdr[8 + 8 + 3] = 3;  // the width, with IHDR's CRC left as it was
    EXPECT_FALSE(complete(ihdr, 3, 3));
    std::string signature = png_;
    signature[1] = 'p';
    EXPECT_FALSE(complete(signature));
}

// The frame's image data with one byte changed and every CRC made right again: only
// inflating it finds the damage.
TEST_F(BatchCompletePng, imageDataThatDoesNotInflateToItsRowsIsNot) {
    std::string corrupt = png_;
    const std::size_t idat = png_.find("IDAT");
    ASSERT_NE(idat, std::string::npos);
    const std::size_t length = image::bigEndian32(png_, idat - 4);
    corrupt[idat + 4 + length / 2] = char(corrupt[idat + 4 + length / 2] ^ 0x55);
    const std::string typeAndData = corrupt.substr(idat, 4 + length);
    const uint32_t crc = uint32_t(crc32(0L, reinterpret_cast<const Bytef*>(typeAndData.data()), uInt(typeAndData.size())));
    for (int i = 0; i < 4; ++i) corrupt[idat + 4 + length + i] = char(crc >> (24 - 8 * i) & 0xff);
    EXPECT_FALSE(complete(corrupt));
    // Rows of another size (a 5 x 3 image's data under a 5 x 2 header) are not either.
    EXPECT_FALSE(complete(realPng(5, 2).substr(0, 33) + png_.substr(33), 5, 2));
}

TEST_F(BatchCompletePng, anythingAfterIendIsNot) {
    EXPECT_FALSE(complete(png_ + "x"));
    EXPECT_FALSE(complete(png_ + png_.substr(8)));
}

TEST_F(BatchCompletePng, aChunkLengthPastTheEndIsNot) {
    std::string length = png_;
    length[8] = char(0x7f);  // IHDR's length: about 2 GiB
    EXPECT_FALSE(complete(length));
    length[8] = char(0xff);  // over the PNG limit
    EXPECT_FALSE(complete(length));
}

TEST_F(BatchCompletePng, whatIsNotAReadableFileIsNot) {
    EXPECT_FALSE(image::isCompletePng(dir_.path() / "missing.png", 5, 3));
    EXPECT_FALSE(image::isCompletePng(dir_.path(), 5, 3));
    EXPECT_FALSE(image::isCompletePng("/dev/zero", 5, 3));  // refused before reading, not read forever
}

TEST(BatchManifest, aLineHasItsFieldsInOrder) {
    const ManifestEntry entry{7, "out/0007.png", "{\"theta\":30,\"phi\":0}", 0.25f, "ab12"};
    EXPECT_EQ(manifestLine(entry),
              "{\"index\":7,\"file\":\"out/0007.png\",\"parameters\":{\"theta\":30,\"phi\":0},\"time\":0.25,"
              "\"sha256\":\"ab12\"}");
}

TEST(BatchManifest, floatsAreShortestAndNamesEscaped) {
    const ManifestEntry entry{0, "a \"b\"\\c\n.png", parametersJson({{"theta", 0.1f}, {"phi", -30.0f}}), 0.1f, ""};
    EXPECT_EQ(entry.parametersJson, "{\"theta\":0.1,\"phi\":-30}");
    const std::string line = manifestLine(entry);
    EXPECT_EQ(line,
              "{\"index\":0,\"file\":\"a \\\"b\\\"\\\\c\\n.png\",\"parameters\":{\"theta\":0.1,\"phi\":-30},\"time\":0.1,"
              "\"sha256\":\"\"}");
    const auto parsed = nlohmann::json::parse(line);
    EXPECT_EQ(parsed["file"], "a \"b\"\\c\n.png");
    EXPECT_EQ(parsed["time"].get<float>(), 0.1f);
    EXPECT_EQ(parametersJson({}), "{}");
}

// The indices the manifest's lines list, as a set.
std::set<std::size_t> manifestIndices(const std::filesystem::path& path) {
    std::set<std::size_t> indices;
    for (const ListedLine& line : manifestLines(path)) indices.insert(line.index);
    return indices;
}

std::string entryLine(std::size_t index) {
    return manifestLine({index, std::string("f").append(std::to_string(index)).append(".png"), "{}", 0.0f, "00"}) + "\n";
}

TEST(BatchManifest, indicesOfAnExistingManifest) {
    const test::TempDir dir;
    EXPECT_TRUE(manifestIndices(dir.path() / "missing.jsonl").empty());
    EXPECT_TRUE(manifestIndices(dir.write("empty.jsonl", "")).empty());
    const auto path = dir.write("m.jsonl", entryLine(0) + entryLine(5) + "\n" + entryLine(1));
    EXPECT_EQ(manifestIndices(path), (std::set<std::size_t>{0, 1, 5}));
}

TEST(BatchManifest, eachLineKeepsItsShaAndTextForARewrite) {
    const test::TempDir dir;
    const std::vector<ListedLine> lines = manifestLines(dir.write("m.jsonl", entryLine(4) + "\n" + entryLine(2)));
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_EQ(lines[0].index, 4u);
    EXPECT_EQ(lines[0].sha256, "00");
    EXPECT_EQ(lines[0].text + "\n", entryLine(4));
    EXPECT_EQ(lines[1].text + "\n", entryLine(2));
}

TEST(BatchManifest, aLineCutShortAtTheEndIsIgnored) {
    const test::TempDir dir;
    const std::string cut = entryLine(3).substr(0, 20);
    EXPECT_EQ(manifestIndices(dir.write("m.jsonl", entryLine(0) + entryLine(1) + cut)), (std::set<std::size_t>{0, 1}));
    // Even whole but for its newline: the frame is rendered again rather than trusted.
    const std::string unended = entryLine(3).substr(0, entryLine(3).size() - 1);
    EXPECT_EQ(manifestIndices(dir.write("n.jsonl", entryLine(0) + unended)), (std::set<std::size_t>{0}));
}

TEST(BatchManifest, anyOtherBadLineIsRefusedAtFileAndLine) {
    const test::TempDir dir;
    for (const std::string& bad : {entryLine(3).substr(0, 20), std::string("[1]"), std::string("{\"index\":-1}"),
                                  std::string("{\"index\":1,\"file\":\"f\",\"parameters\":{},\"time\":0}")}) {
        const auto path = dir.write("m.jsonl", entryLine(0) + bad + "\n" + entryLine(1));
        EXPECT_EQ(batchErrorOf([&] { manifestIndices(path); }),
                  path.string() + ":2: not a manifest entry (an object with index, file, parameters, time and sha256)")
            << bad;
    }
}

}  // namespace
}  // namespace vkphong::batch
