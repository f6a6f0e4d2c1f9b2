#include "batch/frame_encoders.h"

#include "io/sha256.h"

#include <algorithm>
#include <string_view>
#include <utility>

namespace vkphong::capture {

std::vector<batch::ExtraFile> writeFrameInstruments(const InstrumentJob& job) {
    const WrittenInstruments written = writeInstruments(job.outputs, job.frame);
    std::vector<batch::ExtraFile> extras;
    const InstrumentOutputs& out = job.outputs;
    if (out.depth) extras.push_back({"depth", out.depth->given().string(), written.depthSha256});
    if (out.ids) extras.push_back({"ids", out.ids->given().string(), written.idsSha256});
    if (out.legend) extras.push_back({"legend", out.legend->given().string(), written.legendSha256});
    return extras;
}

FrameEncoders::FrameEncoders(uint32_t width, uint32_t height, unsigned threads)
    : width_(width), height_(height), capacity_(2 * std::max(1u, threads)) {
    for (unsigned i = 0; i < std::max(1u, threads); ++i) workers_.emplace_back([this] { work(); });
}

FrameEncoders::~FrameEncoders() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    changed_.notify_all();
    for (std::thread& worker : workers_) worker.join();
}

void FrameEncoders::rethrowError() {
    if (error_) std::rethrow_exception(error_);
}

void FrameEncoders::push(FrameJob job) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return queue_.size() < capacity_ || error_; });
    rethrowError();
    queue_.push_back(std::move(job));
    changed_.notify_all();
}

std::vector<FrameDone> FrameEncoders::takeDone() {
    std::lock_guard lock(mutex_);
    return std::exchange(done_, {});
}

std::vector<FrameDone> FrameEncoders::finish() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return (queue_.empty() && busy_ == 0) || error_; });
    rethrowError();
    return std::exchange(done_, {});
}

// The instruments first, so a frame whose colour image is on disk has them all
// (--skip-existing checks each file anyway).
FrameDone FrameEncoders::encodeAndWrite(const FrameJob& job) const {
    std::vector<batch::ExtraFile> extras;
    if (job.instruments) extras = writeFrameInstruments(*job.instruments);
    const std::vector<uint8_t> png = image::encodePng(width_, height_, job.rgba, job.text);
    job.output.write(png);
    const std::string_view bytes(reinterpret_cast<const char*>(png.data()), png.size());
    return {job.index, job.output.given().string(), job.parametersJson, job.time, io::sha256Hex(bytes),
            std::move(extras)};
}

// Stopping waits for the queue to empty: a frame that was pushed is written.
void FrameEncoders::work() {
    std::unique_lock lock(mutex_);
    for (;;) {
        changed_.wait(lock, [&] { return !queue_.empty() || stopping_; });
        if (queue_.empty() || error_) return;
        FrameJob job = std::move(queue_.front());
        queue_.pop_front();
        ++busy_;
        lock.unlock();
        std::exception_ptr failure;
        FrameDone done;
        try {
            done = encodeAndWrite(job);
        } catch (...) {
            failure = std::current_exception();
        }
        lock.lock();
        --busy_;
        if (failure && !error_) error_ = failure;
        if (!failure) done_.push_back(std::move(done));
        changed_.notify_all();
    }
}

}  // namespace vkphong::capture
