// capture --output-depth and --output-ids (docs/cli.md, "Depth and ID images"), end to end:
// the depth image's 16-bit values are the formula's at a known eye depth (read by ffmpeg,
// a decoder nobody here wrote, and by the image library's), the ID image's regions are
// the draws' coverage, a batch writes one of each per frame equal to single captures and
// lists them, and bad requests are refused before anything renders.
#include "batch_fixture.h"
#include "cli_fixture.h"

#include "image/png_grey16.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <csignal>
#include <map>
#include <set>
#include <sys/wait.h>
#include <thread>

namespace vkphong::test {
namespace {

constexpr int kWidth = 96, kHeight = 72;

// Boxes of the given nodes under "world", lit so that no face is black (the background).
std::string boxesScene(const std::string& children, const std::string& camera) {
    return R"({ "format": "vkphong-scene/1", "camera": )" + camera + R"(,
    "lighting": { "ambient": [0.3, 0.3, 0.3], "lights": [ { "type": "directional", "to_light": [0.3, 0.5, 1] } ] },
    "materials": { "grey": { "ka": [1, 1, 1], "kd": [0.7, 0.7, 0.7] }, "red": { "ka": [1, 0.2, 0.2], "kd": [0.7, 0.1, 0.1] } },
    "root": { "name": "world", "children": [ )" + children + "] } }";
}

const std::string kFrontCamera = R"({ "eye": [0, 0, 10], "center": [0, 0, 0], "up": [0, 1, 0], "near": 1, "far": 20 })";

// Three boxes that overlap on screen: b behind a, c in front of both.
const std::map<std::string, std::string> kBoxes{
    {"a", R"({ "name": "a", "transform": [ { "translate": [-0.5, 0, 0] }, { "scale": [2, 2, 2] } ],
              "geometry": [ { "mesh": "box", "material": "grey" } ] })"},
    {"b", R"({ "name": "b", "transform": [ { "translate": [0.7, 0.4, -2] }, { "scale": [2, 2, 2] } ],
              "geometry": [ { "mesh": "box", "material": "red" } ] })"},
    {"c", R"({ "name": "c", "transform": [ { "translate": [0.1, -0.7, 1.5] } ],
              "geometry": [ { "mesh": "box", "material": "grey" } ] })"},
};

image::DecodedGrey16 readGrey16(const fs::path& path) { return image::decodeGrey16Png(readBytes(path)); }

std::string textOf(const image::DecodedGrey16& png, const std::string& key) {
    for (const image::PngText& t : png.text)
        if (t.key == key) return t.value;
    return "(none)";
}

// What ffmpeg decodes the 16-bit PNG to, as little-endian samples.
std::vector<uint16_t> ffmpegSamples(const fs::path& png) {
    const RunResult r = runCommand("/usr/bin/ffmpeg", {"-v", "error", "-i", png.string(), "-f", "rawvideo", "-pix_fmt",
                                                       "gray16le", "-"});
    EXPECT_EQ(r.status, 0) << r.err;
    std::vector<uint16_t> samples(r.out.size() / 2);
    for (std::size_t i = 0; i < samples.size(); ++i)
        samples[i] = uint16_t(uint8_t(r.out[2 * i]) | uint8_t(r.out[2 * i + 1]) << 8);
    return samples;
}

class InstrumentOutputs : public Cli {
protected:
    RunResult capture(const fs::path& scene, std::vector<std::string> args) const {
        args.insert(args.begin(), {"capture", scene.string(), "--width", std::to_string(kWidth), "--height",
                                   std::to_string(kHeight)});
        return vkphong(args);
    }
    fs::path scene(const std::string& name, const std::vector<std::string>& boxes) const {
        std::string children;
        for (const std::string& box : boxes) children += (children.empty() ? "" : ", ") + kBoxes.at(box);
        return write(name, boxesScene(children, kFrontCamera));
    }
    std::string path(const std::string& name) const { return (dir / name).string(); }
};

// Box a alone, seen face-on from z = 10 with near 1 and far 20: its front face (z = 1 in
// world space, the box 2 units deep) is at eye depth 9, so 65535 * (9 - 1) / 19 =
// 27593.68, rounded 27594 (a fraction that tells rounding from truncation).
TEST_F(InstrumentOutputs, theDepthImageHoldsTheFormulasValueAtAKnownDepthAndFarForTheBackground) {
    const std::string onlyA = boxesScene(R"({ "name": "a", "transform": [ { "scale": [2, 2, 2] } ],
        "geometry": [ { "mesh": "box", "material": "grey" } ] })", kFrontCamera);
    const RunResult r = capture(write("a.json", onlyA), {"-o", path("c.png"), "--output-depth", path("d.png")});
    ASSERT_EQ(r.status, 0) << r.err;
    const image::DecodedGrey16 own = readGrey16(dir / "d.png");
    ASSERT_EQ(own.width, unsigned(kWidth));
    ASSERT_EQ(own.height, unsigned(kHeight));
    const std::size_t centre = std::size_t(kHeight / 2) * kWidth + kWidth / 2;
    const uint16_t expected = uint16_t(std::lround(65535.0 * (9.0 - 1.0) / (20.0 - 1.0)));
    EXPECT_EQ(expected, 27594);
    EXPECT_EQ(own.samples[centre], expected);
    EXPECT_EQ(own.samples[0], 65535);  // the top left corner: background
    EXPECT_EQ(textOf(own, "vkphong.near"), "1");
    EXPECT_EQ(textOf(own, "vkphong.far"), "20");
    EXPECT_NE(textOf(own, "vkphong.scene-sha256"), "(none)");  // the usual metadata too
    if (!fs::exists("/usr/bin/ffmpeg")) GTEST_SKIP() << "no ffmpeg to cross-check with";
    EXPECT_EQ(ffmpegSamples(dir / "d.png"), own.samples);
}

// Where the ID image says draw k covers, draw k alone covers too (others may hide part
// of it in the full picture); the regions together are what the full capture drew.
TEST_F(InstrumentOutputs, theIdRegionsAreTheDrawsCoverageAndTheLegendNamesThem) {
    const std::vector<std::string> names{"a", "b", "c"};
    const RunResult r = capture(scene("abc.json", names),
                                {"-o", path("full.png"), "--output-ids", path("ids.png")});
    ASSERT_EQ(r.status, 0) << r.err;
    const image::DecodedGrey16 ids = readGrey16(dir / "ids.png");
    const Image full = readPng(path("full.png"));
    const auto drawn = [](const Image& image, std::size_t i) {
        return image.rgba[4 * i] != 0 || image.rgba[4 * i + 1] != 0 || image.rgba[4 * i + 2] != 0;
    };
    std::vector<std::size_t> seen(names.size() + 1);
    for (std::size_t i = 0; i < ids.samples.size(); ++i) {
        ASSERT_LE(ids.samples[i], names.size());
        ++seen[ids.samples[i]];
        EXPECT_EQ(ids.samples[i] != 0, drawn(full, i)) << "pixel " << i;
    }
    for (std::size_t k = 0; k < names.size(); ++k) {
        ASSERT_GT(seen[k + 1], 0u) << names[k] << " shows somewhere";
        ASSERT_EQ(capture(scene(names[k] + ".json", {names[k]}), {"-o", path(names[k] + ".png")}).status, 0);
        const Image alone = readPng(path(names[k] + ".png"));
        std::size_t covers = 0;
        for (std::size_t i = 0; i < ids.samples.size(); ++i) {
            covers += drawn(alone, i);
            if (ids.samples[i] == k + 1) {
                ASSERT_TRUE(drawn(alone, i)) << names[k] << " at pixel " << i;
            }
        }
        // a and c hide part of b, and c part of a: the superset had work to do.
        if (k < 2) EXPECT_GT(covers, seen[k + 1]) << names[k];
        else EXPECT_EQ(covers, seen[k + 1]) << names[k] << " is in front of both";
    }
    const nlohmann::json legend = nlohmann::json::parse(readBytes(dir / "ids.json"));
    EXPECT_EQ(legend["background"], 0);
    ASSERT_EQ(legend["ids"].size(), names.size());
    for (std::size_t k = 0; k < names.size(); ++k) {
        const nlohmann::json& entry = legend["ids"][k];
        EXPECT_EQ(entry["index"], k + 1);
        EXPECT_EQ(entry["draw"], k);
        EXPECT_EQ(entry["node"], "world/" + names[k]);
        EXPECT_EQ(entry["geometry"], 0);
        EXPECT_EQ(entry["mesh"], "box");
        EXPECT_EQ(entry["material"], k == 1 ? "red" : "grey");
    }
}

// The instruments are at one sample per pixel: with --samples 4 they are the same.
TEST_F(InstrumentOutputs, multisamplingLeavesTheDepthAndIdImagesAsAtOneSample) {
    const fs::path abc = scene("abc.json", {"a", "b", "c"});
    for (const char* samples : {"1", "4"})
        ASSERT_EQ(capture(abc, {"-o", path("c.png"), "--samples", samples, "--output-depth",
                                path(std::string("d").append(samples).append(".png")), "--output-ids",
                                path(std::string("i").append(samples).append(".png"))})
                      .status,
                  0);
    EXPECT_EQ(readGrey16(dir / "d1.png").samples, readGrey16(dir / "d4.png").samples);
    EXPECT_EQ(readGrey16(dir / "i1.png").samples, readGrey16(dir / "i4.png").samples);
}

TEST_F(InstrumentOutputs, aMissingFolderForTheIdsFailsBeforeRenderingAndWritesNothing) {
    const RunResult r = capture(scene("abc.json", {"a"}), {"-o", path("c.png"), "--output-ids",
                                                           path("missing/ids.png"), "--timings"});
    expectFailure(r, 1, "missing/ids.png: cannot write: folder ");  // as -o into a missing folder
    EXPECT_EQ(r.err.find("vkphong-timing"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "c.png"));
    EXPECT_EQ(filesInDir(), 1u);  // the scene alone
}

TEST_F(InstrumentOutputs, customShadersStandardOutputRawBatchesAndSharedFilesAreRefusedNamingTheOption) {
    const fs::path abc = scene("abc.json", {"a"});
    const fs::path frag = write("f.frag", "#version 450\nlayout(location = 0) out vec4 c;\nvoid main() { c = vec4(1); }\n");
    expectFailure(capture(abc, {"-o", path("c.png"), "--output-depth", path("d.png"), "--frag", frag.string()}), 2,
                  "--output-depth: not with --frag");
    expectFailure(capture(abc, {"-o", path("c.png"), "--output-ids", "-"}), 2, "--output-ids -: not standard output");
    expectFailure(capture(abc, {"-o", "-", "--frames", "0:1", "--output-depth", path("d_%d.png")}), 2,
                  "--output-depth: not with -o -");
    expectFailure(capture(abc, {"-o", path("c_%d.png"), "--frames", "0:1", "--output-ids", path("i.png")}), 2,
                  "--output-ids " + path("i.png") + ": a batch output needs one %d");
    // One file for two outputs: one would overwrite the other.
    expectFailure(capture(abc, {"-o", path("c.png"), "--output-ids", (dir / "." / "c.png").string()}), 2,
                  "c.png: the same file as --output");
    expectFailure(capture(abc, {"-o", path("c.json"), "--output-ids", path("c.png")}), 2,
                  "--output-ids's legend " + path("c.json") + ": the same file as --output");
    expectFailure(capture(abc, {"-o", path("c_%d.png"), "--frames", "0:1", "--output-depth", path("c_%d.png")}), 2,
                  "--output-depth " + path("c_0.png") + ": the same file as --output");
    EXPECT_EQ(filesInDir(), 2u);  // the scene and the shader
}

class InstrumentBatch : public Batch {};

// Two frames of a sweep: one image of each kind per frame, equal in pixels to the single
// capture at that value, each listed in the manifest with its file's sha256.
TEST_F(InstrumentBatch, aSweepWritesEachFramesDepthIdsAndLegendAsSingleCapturesDo) {
    const RunResult r = capture(kRobot, {"-o", (dir / "out_%02d.png").string(), "--sweep", "theta=0:90:2",
                                         "--output-depth", (dir / "d_%02d.png").string(), "--output-ids",
                                         (dir / "i_%02d.png").string(), "--manifest", (dir / "m.jsonl").string()});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::vector<nlohmann::json> lines = manifest(dir / "m.jsonl");
    ASSERT_EQ(lines.size(), 2u);
    for (int frame = 0; frame < 2; ++frame) {
        const std::string n = std::string("0").append(std::to_string(frame));
        const RunResult single = capture(kRobot, {"-o", (dir / "s.png").string(), "--set", frame ? "theta=90" : "theta=0",
                                                  "--output-depth", (dir / "sd.png").string(), "--output-ids",
                                                  (dir / "si.png").string()});
        ASSERT_EQ(single.status, 0) << single.err;
        EXPECT_EQ(readGrey16(dir / ("d_" + n + ".png")).samples, readGrey16(dir / "sd.png").samples) << frame;
        EXPECT_EQ(readGrey16(dir / ("i_" + n + ".png")).samples, readGrey16(dir / "si.png").samples) << frame;
        EXPECT_EQ(readBytes(dir / ("i_" + n + ".json")), readBytes(dir / "si.json")) << frame;
        // The manifest lists frames as they finish, which two encoder threads may swap.
        const auto listed = std::find_if(lines.begin(), lines.end(), [&](const nlohmann::json& l) { return l["index"] == frame; });
        ASSERT_NE(listed, lines.end()) << frame;
        const nlohmann::json& line = *listed;
        EXPECT_EQ(line["depth"], (dir / ("d_" + n + ".png")).string());
        EXPECT_EQ(line["ids"], (dir / ("i_" + n + ".png")).string());
        EXPECT_EQ(line["legend"], (dir / ("i_" + n + ".json")).string());
        for (const char* key : {"depth", "ids", "legend"}) {
            const RunResult sha = runCommand("/usr/bin/sha256sum", {line[key].get<std::string>()});
            EXPECT_EQ(sha.out.substr(0, 64), line[std::string(key) + "_sha256"]) << key;
        }
    }
}

// --skip-existing: a frame with its depth image missing is not done; the others are skipped.
TEST_F(InstrumentBatch, skipExistingRedoesAFrameWhoseDepthImageIsMissing) {
    const std::vector<std::string> args{"-o", (dir / "out_%d.png").string(), "--sweep", "theta=0:90:2",
                                        "--output-depth", (dir / "d_%d.png").string(), "--skip-existing",
                                        "--progress", "jsonl"};
    ASSERT_EQ(capture(kRobot, args).status, 0);
    const std::string depth1 = readBytes(dir / "d_1.png");
    fs::remove(dir / "d_1.png");
    const RunResult again = capture(kRobot, args);
    ASSERT_EQ(again.status, 0) << again.err;
    std::map<int, bool> skipped;  // by frame, from the progress lines
    std::istringstream lines(again.err);
    for (std::string line; std::getline(lines, line);) {
        const nlohmann::json progress = nlohmann::json::parse(line);
        if (progress.contains("index")) skipped[progress["index"].get<int>()] = progress["skipped"].get<bool>();
    }
    EXPECT_EQ(skipped, (std::map<int, bool>{{0, true}, {1, false}})) << again.err;
    EXPECT_EQ(readGrey16(dir / "d_1.png").samples, image::decodeGrey16Png(depth1).samples);
}

// SIGINT part way: exit 130, and every file in the folder is one a manifest line lists
// (colour, depth, ids, legend), each whole; no temporary or unlisted file is left.
TEST_F(InstrumentBatch, sigintLeavesOnlyListedCompleteFramesWithTheirImagesAndLegends) {
    const fs::path out = dir / "out", manifestFile = dir / "m.jsonl";
    fs::create_directories(out);
    const std::vector<std::string> args{"capture", kRobot, "--sweep", "theta=-180:180:600", "--width", "128",
                                        "--height", "128", "-o", (out / "%04d.png").string(), "--output-depth",
                                        (out / "d%04d.png").string(), "--output-ids", (out / "i%04d.png").string(),
                                        "--manifest", manifestFile.string()};
    const pid_t pid = spawn(VKPHONG_BINARY, args, {}, (dir / "out.txt").string(), (dir / "err.txt").string());
    const auto listed = [&] {
        const std::string text = readBytes(manifestFile);
        return std::size_t(std::count(text.begin(), text.end(), '\n'));
    };
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (listed() < 5 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ::kill(pid, SIGINT);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << readBytes(dir / "err.txt");
    EXPECT_EQ(WEXITSTATUS(status), 130) << readBytes(dir / "err.txt");
    std::set<std::string> inManifest, inFolder;
    for (const nlohmann::json& line : manifest(manifestFile))
        for (const char* key : {"file", "depth", "ids", "legend"})
            inManifest.insert(fs::path(line[key].get<std::string>()).filename().string());
    for (const auto& entry : fs::directory_iterator(out)) inFolder.insert(entry.path().filename().string());
    EXPECT_GE(inManifest.size(), 4u * 5u);
    EXPECT_LT(inManifest.size(), 4u * 600u) << "finished before the signal: the test proves nothing";
    EXPECT_EQ(inFolder, inManifest);
    for (const std::string& name : inFolder) {
        if (name.starts_with("d") || (name.starts_with("i") && name.ends_with(".png")))
            EXPECT_EQ(readGrey16(out / name).samples.size(), 128u * 128u) << name;
        else if (name.ends_with(".json"))
            EXPECT_FALSE(nlohmann::json::parse(readBytes(out / name))["ids"].empty()) << name;
        else
            EXPECT_FALSE(readPng((out / name).string()).rgba.empty()) << name;
    }
}

}  // namespace
}  // namespace vkphong::test
