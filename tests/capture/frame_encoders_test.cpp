// FrameEncoders: every pushed frame is written and reported once, in push order with one
// worker; a full queue makes push() wait (memory stays flat) until a worker takes a frame;
// a worker's error reaches the rendering thread.
#include "batch/frame_encoders.h"

#include "file_text.h"
#include "test_util.h"

#include "io/sha256.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <fcntl.h>
#include <set>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

namespace vkphong::capture {
namespace {

constexpr uint32_t kSide = 2;

FrameJob job(std::size_t index, const std::filesystem::path& path) {
    FrameJob frame{index, io::OutputFile(path), std::vector<uint8_t>(kSide * kSide * 4, uint8_t(index * 10)), {}, {}, 0.0f};
    frame.parametersJson = "{\"theta\":" + std::to_string(index) + "}";
    frame.time = float(index) * 0.5f;
    return frame;
}

// "f7.png"; not "f" + ...: GCC 12 warns falsely (-Wrestrict) on that.
std::string frameName(std::size_t index) {
    std::string name(1, 'f');
    return name.append(std::to_string(index)).append(".png");
}

std::string pngOf(std::size_t index) {
    const std::vector<uint8_t> png = image::encodePng(kSide, kSide, std::vector<uint8_t>(kSide * kSide * 4, uint8_t(index * 10)), {});
    return std::string(png.begin(), png.end());
}

TEST(FrameEncoders, oneWorkerReportsFramesInPushOrder) {
    const test::TempDir dir;
    std::vector<FrameDone> done;
    {
        FrameEncoders encoders(kSide, kSide, 1);
        for (std::size_t i = 0; i < 5; ++i) encoders.push(job(i, dir.path() / frameName(i)));
        done = encoders.finish();
        EXPECT_TRUE(encoders.takeDone().empty());  // finish() took them all
    }
    ASSERT_EQ(done.size(), 5u);
    for (std::size_t i = 0; i < 5; ++i) {
        const std::filesystem::path path = dir.path() / frameName(i);
        EXPECT_EQ(done[i].index, i);
        EXPECT_EQ(done[i].file, path.string());
        EXPECT_EQ(done[i].parametersJson, "{\"theta\":" + std::to_string(i) + "}");
        EXPECT_EQ(done[i].time, float(i) * 0.5f);
        EXPECT_EQ(test::fileText(path), pngOf(i));
        EXPECT_EQ(done[i].sha256, io::sha256Hex(pngOf(i)));
    }
}

TEST(FrameEncoders, severalWorkersWriteEveryFrameOnce) {
    const test::TempDir dir;
    FrameEncoders encoders(kSide, kSide, 3);
    for (std::size_t i = 0; i < 12; ++i) encoders.push(job(i, dir.path() / frameName(i)));
    std::multiset<std::size_t> indices;
    for (const FrameDone& frame : encoders.finish()) indices.insert(frame.index);
    std::multiset<std::size_t> expected;
    for (std::size_t i = 0; i < 12; ++i) expected.insert(i);
    EXPECT_EQ(indices, expected);
}

// One worker holds frame 0, blocked writing to a FIFO nobody reads yet; the queue holds
// two frames per worker, so of frames 1, 2 and 3 one cannot be queued: pushing them
// waits until the FIFO is read and frame 0 is written.
TEST(FrameEncoders, pushWaitsWhileTheQueueIsFull) {
    const test::TempDir dir;
    const std::filesystem::path fifo = dir.path() / "fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    FrameEncoders encoders(kSide, kSide, 1);
    encoders.push(job(0, fifo));
    encoders.push(job(1, dir.path() / "f1.png"));
    std::atomic<bool> pushed{false};
    std::thread pusher([&] {
        encoders.push(job(2, dir.path() / "f2.png"));
        encoders.push(job(3, dir.path() / "f3.png"));
        pushed = true;
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_FALSE(pushed);
    EXPECT_TRUE(encoders.takeDone().empty());  // nothing written while frame 0 blocks

    const int reader = ::open(fifo.c_str(), O_RDONLY);
    ASSERT_GE(reader, 0);
    std::string read;
    char buffer[4096];
    for (ssize_t n; (n = ::read(reader, buffer, sizeof buffer)) > 0;) read.append(buffer, std::size_t(n));
    ::close(reader);
    pusher.join();
    EXPECT_TRUE(pushed);
    EXPECT_EQ(read, pngOf(0));
    const std::vector<FrameDone> done = encoders.finish();
    ASSERT_EQ(done.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(done[i].index, i);
    EXPECT_EQ(done[0].sha256, io::sha256Hex(pngOf(0)));
}

TEST(FrameEncoders, aWorkersErrorIsRethrownByFinish) {
    const test::TempDir dir;
    const std::filesystem::path gone = dir.path() / "gone";
    std::filesystem::create_directory(gone);
    FrameJob frame = job(0, gone / "f0.png");  // checked while the folder exists
    std::filesystem::remove(gone);
    FrameEncoders encoders(kSide, kSide, 1);
    encoders.push(std::move(frame));
    EXPECT_THROW(encoders.finish(), io::WriteError);
}

}  // namespace
}  // namespace vkphong::capture
