// Interrupted batches (docs/cli.md, "Additions"): SIGINT or SIGTERM leaves complete frames,
// listed, no partial file, exit status 130; after a kill, --skip-existing finishes the
// set without redoing a complete frame.
#include "batch_fixture.h"
#include "png_chunks.h"

#include <chrono>
#include <csignal>
#include <fstream>
#include <map>
#include <sys/wait.h>
#include <thread>

namespace vkphong::test {
namespace {

using BatchCaptureResume = Batch;
using namespace std::chrono_literals;

std::string binary() {
    const char* other = std::getenv("VKPHONG_TEST_BINARY");
    return other && *other ? other : VKPHONG_BINARY;
}

// 600 frames at 256x256: long enough to be stopped part way on any machine here.
std::vector<std::string> longSweep(const fs::path& out, const fs::path& manifest) {
    return {"capture", kRobot, "--sweep", "theta=-180:180:600", "--width", "256", "--height", "256",
            "-o", (out / "%04d.png").string(), "--manifest", manifest.string()};
}

std::size_t lineCount(const fs::path& path) {
    const std::string text = readBytes(path);
    return std::size_t(std::count(text.begin(), text.end(), '\n'));
}

// Starts the batch and sends `signal` once `frames` are listed; returns the wait status.
int stopAfter(const std::vector<std::string>& args, const fs::path& manifest, std::size_t frames, int signal,
              const fs::path& logs) {
    const pid_t pid = spawn(binary(), args, {}, (logs / "out").string(), (logs / "err").string());
    const auto deadline = std::chrono::steady_clock::now() + 120s;
    while (lineCount(manifest) < frames && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(5ms);
    ::kill(pid, signal);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return status;
}

// The frames listed are exactly the PNGs there, each complete, and nothing else is there.
void expectListedAreExactlyTheFiles(const fs::path& out, const fs::path& manifest) {
    std::set<std::string> listed;
    for (std::istringstream in(readBytes(manifest)); !in.eof();) {
        std::string line;
        if (!std::getline(in, line) || line.empty()) continue;
        const nlohmann::json entry = nlohmann::json::parse(line);
        EXPECT_TRUE(listed.insert(fs::path(entry["file"].get<std::string>()).filename().string()).second) << line;
    }
    std::set<std::string> files;
    for (const auto& entry : fs::directory_iterator(out)) files.insert(entry.path().filename().string());
    EXPECT_EQ(files, listed);
    for (const std::string& name : files) EXPECT_FALSE(readPng((out / name).string()).rgba.empty()) << name;
}

TEST_F(BatchCaptureResume, sigintAndSigtermLeaveOnlyCompleteListedFramesAndExit130) {
    for (const int signal : {SIGINT, SIGTERM}) {
        const fs::path out = dir / ("out" + std::to_string(signal)), manifest = dir / ("m" + std::to_string(signal));
        fs::create_directories(out);
        const int status = stopAfter(longSweep(out, manifest), manifest, 5, signal, dir);
        ASSERT_TRUE(WIFEXITED(status)) << "signal " << signal << " killed it: " << readBytes(dir / "err");
        EXPECT_EQ(WEXITSTATUS(status), 130) << readBytes(dir / "err");
        const std::size_t listed = lineCount(manifest);
        EXPECT_GE(listed, 5u);
        EXPECT_LT(listed, 600u) << "finished before the signal: the test proves nothing";
        expectListedAreExactlyTheFiles(out, manifest);
    }
}

// Killed outright (no chance to tidy up), then run again with --skip-existing: every
// frame is there once, the ones from the first run untouched, the manifest complete.
TEST_F(BatchCaptureResume, skipExistingAfterAKillCompletesTheSetWithoutRedoingFrames) {
    const fs::path out = dir / "out", manifest = dir / "m.jsonl";
    fs::create_directories(out);
    std::vector<std::string> args = longSweep(out, manifest);
    args[3] = "theta=-180:180:60";  // 60 frames
    stopAfter(args, manifest, 10, SIGKILL, dir);
    std::map<std::string, fs::file_time_type> before;
    for (const auto& entry : fs::directory_iterator(out))
        if (entry.path().extension() == ".png") before[entry.path().filename().string()] = entry.last_write_time();
    ASSERT_GE(before.size(), 10u);
    ASSERT_LT(before.size(), 60u) << "finished before the kill: the test proves nothing";
    std::this_thread::sleep_for(20ms);  // a rewrite would show a later mtime

    args.push_back("--skip-existing");
    const RunResult again = runCommand(binary(), args);
    ASSERT_EQ(again.status, 0) << again.err;
    std::size_t pngs = 0;
    for (const auto& entry : fs::directory_iterator(out)) pngs += entry.path().extension() == ".png";
    EXPECT_EQ(pngs, 60u);
    for (const auto& [name, mtime] : before) EXPECT_EQ(fs::last_write_time(out / name), mtime) << name << " was redone";
    std::map<int, int> indices;
    for (const nlohmann::json& line : Batch::manifest(manifest)) ++indices[line["index"].get<int>()];
    EXPECT_EQ(indices.size(), 60u);
    for (const auto& [index, count] : indices) EXPECT_EQ(count, 1) << "index " << index;
}

// A manifest whose last line a kill cut short: the re-run's lines start after the last
// whole one, so every line parses and each frame is listed once.
TEST_F(BatchCaptureResume, aManifestLineCutShortByAKillIsDroppedBeforeAppending) {
    const fs::path out = dir / "out", manifest = dir / "m.jsonl";
    fs::create_directories(out);
    std::vector<std::string> args = longSweep(out, manifest);
    args[3] = "theta=-180:180:3";
    ASSERT_EQ(runCommand(binary(), args).status, 0);
    const std::string whole = readBytes(manifest);
    const std::size_t secondLine = whole.find('\n') + 1;
    std::ofstream(manifest, std::ios::binary | std::ios::trunc) << whole.substr(0, secondLine + 20);  // line 2 torn
    fs::remove(out / "0001.png");
    fs::remove(out / "0002.png");

    args.push_back("--skip-existing");
    const RunResult again = runCommand(binary(), args);
    ASSERT_EQ(again.status, 0) << again.err;
    std::map<int, int> indices;
    for (const nlohmann::json& line : Batch::manifest(manifest)) ++indices[line["index"].get<int>()];
    EXPECT_EQ(indices, (std::map<int, int>{{0, 1}, {1, 1}, {2, 1}}));
}

// Three frames of the arm at 64 x 48 into out/, listed in m.jsonl when `manifest`.
std::vector<std::string> threeFrames(const fs::path& out, const fs::path& manifest) {
    std::vector<std::string> args{"--sweep", "theta=-90:90:3", "-o", (out / "%04d.png").string()};
    if (!manifest.empty()) args.insert(args.end(), {"--manifest", manifest.string()});
    return args;
}

// docs/batch.md's check, word for word: exit 0 when every listed file has its sha256.
RunResult sha256sumCheck(const fs::path& manifest) {
    return runCommand("/bin/sh", {"-c", "cd \"$0\" && jq -r '\"\\(.sha256)  \\(.file)\"' manifest.jsonl | "
                                        "sha256sum --check --quiet",
                                  manifest.parent_path().string()});
}

TEST_F(BatchCaptureResume, aFrameRenderedAgainReplacesItsManifestLineSoSha256sumChecks) {
    const fs::path out = dir / "out", manifest = dir / "manifest.jsonl";
    fs::create_directories(out);
    std::vector<std::string> args = threeFrames(out, manifest);
    ASSERT_EQ(capture(kRobot, args).status, 0);
    ASSERT_EQ(sha256sumCheck(manifest).status, 0);
    fs::remove(out / "0001.png");

    args.push_back("--skip-existing");  // in the new PNG's vkphong.command: other bytes
    const RunResult again = capture(kRobot, args);
    ASSERT_EQ(again.status, 0) << again.err;
    const RunResult check = sha256sumCheck(manifest);
    EXPECT_EQ(check.status, 0) << check.out << check.err;
    std::map<int, int> indices;
    for (const nlohmann::json& line : Batch::manifest(manifest)) ++indices[line["index"].get<int>()];
    EXPECT_EQ(indices, (std::map<int, int>{{0, 1}, {1, 1}, {2, 1}}));
    EXPECT_EQ(pngsIn(out, {}), (std::set<std::string>{"0000.png", "0001.png", "0002.png"}));
}

// `png` with one byte of its image data changed and the CRC made right again: only
// inflating the data finds it.
std::string withCorruptImageData(const std::string& png) {
    std::vector<PngChunk> chunks = pngChunks(png);
    for (PngChunk& chunk : chunks)
        if (chunk.type == "IDAT") chunk.data[chunk.data.size() / 2] = char(chunk.data[chunk.data.size() / 2] ^ 0x55);
    return pngOf(chunks);
}

TEST_F(BatchCaptureResume, skipExistingRendersAgainAFrameWhoseDeflateDataIsCorrupt) {
    const fs::path out = dir / "out";
    fs::create_directories(out);
    std::vector<std::string> args = threeFrames(out, {});
    ASSERT_EQ(capture(kRobot, args).status, 0);
    const std::string good = readBytes(out / "0001.png"), corrupt = withCorruptImageData(good);
    std::ofstream(out / "0001.png", std::ios::binary | std::ios::trunc) << corrupt;

    args.push_back("--skip-existing");
    const RunResult again = capture(kRobot, args);
    ASSERT_EQ(again.status, 0) << again.err;
    EXPECT_TRUE(readBytes(out / "0001.png") != corrupt) << "skipped, not rendered again";
    const Image frame = readPng((out / "0001.png").string());
    ASSERT_FALSE(frame.rgba.empty());
    expectEqualsSingle(out / "0001.png", kRobot, {"theta=0"});
}

TEST_F(BatchCaptureResume, skipExistingRendersAgainACopyOfAnotherFrameTheManifestLists) {
    const fs::path out = dir / "out", manifest = dir / "manifest.jsonl";
    fs::create_directories(out);
    std::vector<std::string> args = threeFrames(out, manifest);
    ASSERT_EQ(capture(kRobot, args).status, 0);
    fs::copy_file(out / "0000.png", out / "0002.png", fs::copy_options::overwrite_existing);

    args.push_back("--skip-existing");
    const RunResult again = capture(kRobot, args);
    ASSERT_EQ(again.status, 0) << again.err;
    EXPECT_TRUE(readBytes(out / "0002.png") != readBytes(out / "0000.png")) << "skipped, not rendered again";
    expectEqualsSingle(out / "0002.png", kRobot, {"theta=90"});
    EXPECT_EQ(sha256sumCheck(manifest).status, 0);
}

TEST_F(BatchCaptureResume, aFolderAtOneFramesPathIsRefusedBeforeAnyFrameIsRendered) {
    const fs::path out = dir / "out";
    fs::create_directories(out);
    std::vector<std::string> args = threeFrames(out, {});
    ASSERT_EQ(capture(kRobot, args).status, 0);
    // Frame 1, in the middle: the first and last frames' paths were checked up front already.
    fs::remove(out / "0000.png");
    fs::remove(out / "0001.png");
    fs::create_directory(out / "0001.png");

    args.push_back("--skip-existing");
    expectFailure(capture(kRobot, args), 2, (out / "0001.png").string());
    EXPECT_FALSE(fs::exists(out / "0000.png")) << "rendered before the folder was found";
}

}  // namespace
}  // namespace vkphong::test
