// Provenance metadata (docs/cli.md, "Additions"): every capture carries tEXt chunks saying
// what made it, from what and on what; `vkphong info FILE.png` prints them;
// --no-metadata leaves them out; the pixels never depend on them.
#include "cli_fixture.h"
#include "png_chunks.h"
#include "png_compare.h"

#include <fstream>
#include <map>

namespace vkphong::test {
namespace {

using Metadata = Cli;

const std::vector<std::string> kSize{"--width", "64", "--height", "48"};

std::string binary() {
    const char* other = std::getenv("VKPHONG_TEST_BINARY");
    return other && *other ? other : VKPHONG_BINARY;
}

// "key: value" lines as a map.
std::map<std::string, std::string> infoLines(const std::string& out) {
    std::map<std::string, std::string> lines;
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);) {
        const std::size_t colon = line.find(": ");
        if (colon != std::string::npos) lines[line.substr(0, colon)] = line.substr(colon + 2);
    }
    return lines;
}

// sha256sum's digest of `path`: a hash computed by another program than vkphong.
std::string sha256sum(const fs::path& path) {
    const RunResult r = runCommand("/usr/bin/sha256sum", {path.string()});
    EXPECT_EQ(r.status, 0) << r.err;
    return r.out.substr(0, 64);
}

TEST_F(Metadata, infoPrintsEveryKeyOfACaptureWithTheValuesUsed) {
    // A scene path with a space and a quote, so the command must be shell-quoted.
    const fs::path scene = write("it's an arm.json", readBytes(kRobot));
    const fs::path out = dir / "arm.png";
    std::vector<std::string> args{"capture", scene.string(), "-o", out.string(), "--set", "theta=60",
                                  "--set",   "phi=1000",     "--shading", "phong", "--interpolation", "gouraud"};
    args.insert(args.end(), kSize.begin(), kSize.end());
    const RunResult capture = vkphong(args);
    ASSERT_EQ(capture.status, 0) << capture.err;

    const RunResult info = vkphong({"info", out.string()});
    ASSERT_EQ(info.status, 0) << info.err;
    std::map<std::string, std::string> keys = infoLines(info.out);
    const RunResult version = vkphong({"--version"});
    EXPECT_EQ(keys["Software"] + "\n", version.out);
    EXPECT_EQ(keys["vkphong.scene-sha256"], sha256sum(scene));
    // phi clamped to its max 150; the rest are the file's values.
    EXPECT_EQ(keys["vkphong.parameters"], R"({"theta":60,"phi":150,"psi":-50,"h1":1,"h2":2,"h3":1.6})");
    EXPECT_EQ(keys["vkphong.time"], "0");
    EXPECT_EQ(keys["vkphong.shading"], R"({"mode":"phong","interpolation":"gouraud","term":"all","color":"linear"})");
    EXPECT_NE(keys["vkphong.device"].find("llvmpipe"), std::string::npos) << info.out;
    EXPECT_EQ(keys["vkphong.driver"].rfind("llvmpipe, Mesa ", 0), 0u) << info.out;
    std::string command = binary();
    command.append(" capture '").append(dir.string()).append("/it'\\''s an arm.json' -o ").append(out.string());
    command.append(" --set theta=60 --set phi=1000 --shading phong --interpolation gouraud --width 64 --height 48");
    EXPECT_EQ(keys["vkphong.command"], command);
    EXPECT_EQ(keys.size(), 8u) << info.out;
}

// docs/cli.md, "--color": a model file is srgb unless told, a scene file linear, and
// the PNG says which; another word is refused before anything renders.
TEST_F(Metadata, theShadingRecordsTheColourEncodingUsed) {
    const std::string model = kScenes + "/../../tests/data/gltf/textured_quad.gltf";
    const auto shading = [&](std::vector<std::string> args) {
        const fs::path out = dir / "c.png";
        args.insert(args.end(), {"-o", out.string()});
        args.insert(args.end(), kSize.begin(), kSize.end());
        const RunResult capture = vkphong(args);
        EXPECT_EQ(capture.status, 0) << capture.err;
        return infoLines(vkphong({"info", out.string()}).out)["vkphong.shading"];
    };
    EXPECT_NE(shading({"capture", model}).find(R"("color":"srgb")"), std::string::npos);
    EXPECT_NE(shading({"capture", model, "--color", "linear"}).find(R"("color":"linear")"), std::string::npos);
    EXPECT_NE(shading({"capture", kRobot, "--color", "srgb"}).find(R"("color":"srgb")"), std::string::npos);
    const RunResult bad = vkphong({"capture", model, "--color", "gamma", "-o", (dir / "bad.png").string()});
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("--color gamma: unknown encoding (encodings: linear, srgb)"), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(dir / "bad.png"));
}

TEST_F(Metadata, theChunksAreTextChunksInTheFile) {
    const fs::path out = dir / "arm.png";
    std::vector<std::string> args{"capture", kRobot, "-o", out.string()};
    args.insert(args.end(), kSize.begin(), kSize.end());
    ASSERT_EQ(vkphong(args).status, 0);
    std::vector<std::string> keys;
    for (const auto& [key, value] : textChunks(readBytes(out))) keys.push_back(key);
    EXPECT_EQ(keys, (std::vector<std::string>{"Software", "vkphong.scene-sha256", "vkphong.parameters", "vkphong.time",
                                              "vkphong.shading", "vkphong.device", "vkphong.driver",
                                              "vkphong.command"}));
}

TEST_F(Metadata, noMetadataWritesNoTextAndTheSamePixels) {
    const fs::path with = dir / "with.png", without = dir / "without.png", again = dir / "again.png";
    for (const auto& [out, extra] : std::vector<std::pair<fs::path, std::vector<std::string>>>{
             {with, {}}, {without, {"--no-metadata"}}, {again, {"--no-metadata"}}}) {
        std::vector<std::string> args{"capture", kRobot, "-o", out.string(), "--set", "psi=20"};
        args.insert(args.end(), kSize.begin(), kSize.end());
        args.insert(args.end(), extra.begin(), extra.end());
        ASSERT_EQ(vkphong(args).status, 0);
    }
    const std::vector<PngChunk> chunks = pngChunks(readBytes(without));
    ASSERT_FALSE(chunks.empty());
    for (const PngChunk& chunk : chunks) EXPECT_TRUE(chunk.type != "tEXt" && chunk.type != "zTXt" && chunk.type != "iTXt");
    EXPECT_FALSE(textChunks(readBytes(with)).empty());

    const RunResult info = vkphong({"info", without.string()});
    EXPECT_EQ(info.status, 0) << info.err;
    EXPECT_NE(info.out.find("no vkphong metadata"), std::string::npos) << info.out;
    EXPECT_EQ(info.out.find("vkphong.device"), std::string::npos) << info.out;

    const Image a = readPng(with.string()), b = readPng(without.string());
    ASSERT_FALSE(a.rgba.empty());
    EXPECT_EQ(a.rgba, b.rgba);
    EXPECT_EQ(readBytes(without), readBytes(again));  // no metadata: byte-identical runs
    EXPECT_NE(readBytes(with), readBytes(without));
}

TEST_F(Metadata, infoOfAMissingFileOrANonPngIsBadInput) {
    expectFailure(vkphong({"info", (dir / "nope.png").string()}), 2, "nope.png");
    const fs::path text = write("scene.png", "{\"format\": \"vkphong-scene/1\"}");
    expectFailure(vkphong({"info", text.string()}), 2, "scene.png: not a PNG file");
    // Cut inside the image data, as a copy that ran out of disk leaves it.
    const fs::path whole = dir / "whole.png";
    std::vector<std::string> args{"capture", kRobot, "-o", whole.string()};
    args.insert(args.end(), kSize.begin(), kSize.end());
    ASSERT_EQ(vkphong(args).status, 0);
    const std::string bytes = readBytes(whole);
    const fs::path cut = write("cut.png", bytes.substr(0, bytes.size() - 40));
    expectFailure(vkphong({"info", cut.string()}), 2, "cut.png: a truncated or corrupt PNG (at byte ");
}

TEST_F(Metadata, infoWithoutAFileStillListsTheDevices) {
    const RunResult r = vkphong({"info"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("devices:"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("maxPushConstantsSize"), std::string::npos) << r.out;
}

// A capture with `extra` chunks (chunkBytes) inserted before its image data.
fs::path captureWithChunks(const fs::path& out, const std::string& extra) {
    std::vector<std::string> args{"capture", kRobot, "-o", out.string()};
    args.insert(args.end(), kSize.begin(), kSize.end());
    EXPECT_EQ(runCommand(binary(), args).status, 0);
    const std::string png = withChunksBeforeImageData(readBytes(out), extra);  // read before the truncation
    std::ofstream(out, std::ios::binary | std::ios::trunc) << png;
    return out;
}

const std::string kNul(1, '\0');

std::string text(const std::string& key, const std::string& value) { return chunkBytes("tEXt", key + kNul + value); }

TEST_F(Metadata, infoEscapesControlCharactersAndInvalidUtf8SoNoLineIsForged) {
    const fs::path png = captureWithChunks(
        dir / "hostile.png",
        text("vkphong.note", "llvmpipe\nvkphong.device: FAKE") +
            text("vkphong.ansi", "\x1b[2J\x1b[31mred\r\x07\x7f tab\there back\\slash as is") +
            text("vkphong.bytes", "caf\xc3\xa9 \xff\xfe \xc3 \xc2\x9b \xed\xa0\x80 \xe2\x82\xac"));
    const RunResult r = vkphong({"info", png.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("vkphong.note: llvmpipe\\nvkphong.device: FAKE\n"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("\nvkphong.device: FAKE"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("vkphong.ansi: \\x1b[2J\\x1b[31mred\\r\\x07\\x7f tab\\there back\\slash as is\n"),
              std::string::npos)
        << r.out;
    // UTF-8 is kept (é, €); a lone or overlong byte, a surrogate and a C1 control are not.
    EXPECT_NE(r.out.find("vkphong.bytes: caf\xc3\xa9 \\xff\\xfe \\xc3 \\xc2\\x9b \\xed\\xa0\\x80 \xe2\x82\xac\n"),
              std::string::npos)
        << r.out;
    for (const char c : r.out) EXPECT_TRUE(c == '\n' || uint8_t(c) >= 0x20) << r.out;
}

TEST_F(Metadata, infoPrintsItxtAndZtxtValues) {
    const std::string euro = "\xe2\x82\xac";
    const fs::path png = captureWithChunks(
        dir / "international.png",
        chunkBytes("iTXt", "vkphong.plain" + kNul + kNul + kNul + "en" + kNul + "Plain" + kNul + "price 5" + euro) +
            chunkBytes("iTXt", "vkphong.packed" + kNul + "\x01" + kNul + "de" + kNul + kNul + zlibStored("packed " + euro)) +
            chunkBytes("zTXt", "vkphong.z" + kNul + kNul + zlibStored("zipped\nline")));
    const RunResult r = vkphong({"info", png.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    std::map<std::string, std::string> keys = infoLines(r.out);
    EXPECT_EQ(keys["vkphong.plain"], "price 5" + euro);
    EXPECT_EQ(keys["vkphong.packed"], "packed " + euro);
    EXPECT_EQ(keys["vkphong.z"], "zipped\\nline");
}

TEST_F(Metadata, aTextOverTheLimitIsLeftOutAndSaidToBe) {
    // 9 MB inflated (a 9 MB zTXt was dropped without a word); the limit is 1 MiB.
    const fs::path png = captureWithChunks(
        dir / "big.png",
        chunkBytes("zTXt", "vkphong.big" + kNul + kNul + zlibStored(std::string(9000000, 'a'))) +
            text("vkphong.after", "still read") +
            chunkBytes("zTXt", "vkphong.bad" + kNul + kNul + "not zlib"));
    const RunResult r = vkphong({"info", png.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "vkphong: warning: " + png.string() +
                         ": left out: zTXt \"vkphong.big\": its text is over the 1048576-byte limit\n"
                         "vkphong: warning: " + png.string() +
                         ": left out: zTXt \"vkphong.bad\": its text does not inflate (corrupt)\n");
    EXPECT_EQ(infoLines(r.out)["vkphong.after"], "still read");
    EXPECT_EQ(r.out.find("aaaa"), std::string::npos);
}

TEST_F(Metadata, infoReadsTheTextWithoutDecodingTheImage) {
    // A header of 16384 x 16384 (1 GiB decoded) over one row of data: info needs only
    // the text, under a 512 MiB address-space limit.
    const std::string ihdr = bigEndian(16384) + bigEndian(16384) + std::string("\x08\x06\x00\x00\x00", 5);
    const fs::path png = write("huge.png", pngOf({{"IHDR", ihdr}, {"tEXt", "vkphong.time" + kNul + "7"},
                                                  {"IDAT", zlibStored(std::string(5, '\0'))}, {"IEND", ""}}));
#ifdef __SANITIZE_ADDRESS__
    GTEST_SKIP() << "ASan reserves more address space than the limit allows";
#endif
    const RunResult r = runCommand("/bin/sh", {"-c", "ulimit -v 524288; exec \"$0\" info \"$1\"", binary(), png.string()});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "vkphong.time: 7\n");
}

}  // namespace
}  // namespace vkphong::test
