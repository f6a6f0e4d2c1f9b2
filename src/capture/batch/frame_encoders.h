// PNG encoding and writing for a batch, on worker threads: the main thread renders and
// pushes each frame's pixels; a small pool encodes them and writes each file atomically
// (io::OutputFile: a temporary beside it, then a rename, so a file at its name is always
// complete). The queue is bounded, so memory stays flat however many frames a batch has:
// push() waits while it is full.
#pragma once

#include "capture/instrument_outputs.h"
#include "capture/batch/manifest.h"
#include "io/output_file.h"
#include "image/png_file.h"

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace vkphong::capture {

// --output-depth / --output-ids of a frame: written before its colour image.
struct InstrumentJob {
    InstrumentOutputs outputs;
    InstrumentFrame frame;
};

struct FrameJob {
    std::size_t index = 0;
    io::OutputFile output;
    std::vector<uint8_t> rgba;
    std::vector<image::PngText> text;
    std::string parametersJson;  // for the manifest
    float time = 0.0f;
    std::optional<InstrumentJob> instruments;
};

// Writes the job's files; the manifest's view of them.
std::vector<batch::ExtraFile> writeFrameInstruments(const InstrumentJob& job);

// A frame whose file is written.
struct FrameDone {
    std::size_t index = 0;
    std::string file;  // as the output pattern made it
    std::string parametersJson;
    float time = 0.0f;
    std::string sha256;  // of the file's bytes
    std::vector<batch::ExtraFile> extras;  // the depth and ID images and the legend, as written
};

class FrameEncoders {
public:
    FrameEncoders(uint32_t width, uint32_t height, unsigned threads);
    ~FrameEncoders();  // waits for the queued frames (they are written, not dropped)
    FrameEncoders(const FrameEncoders&) = delete;
    FrameEncoders& operator=(const FrameEncoders&) = delete;

    // Queues a frame, waiting while the queue is full. Rethrows a worker's error (the
    // first one); after an error no more frames are taken.
    void push(FrameJob job);
    // The frames written since the last call, without waiting.
    std::vector<FrameDone> takeDone();
    // Waits until every queued frame is written; then as takeDone(), or the first error.
    std::vector<FrameDone> finish();

private:
    void work();
    FrameDone encodeAndWrite(const FrameJob& job) const;
    void rethrowError();  // with the lock held

    uint32_t width_, height_;
    std::size_t capacity_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<FrameJob> queue_;
    std::vector<FrameDone> done_;
    std::size_t busy_ = 0;  // jobs taken by a worker and not yet done
    bool stopping_ = false;
    std::exception_ptr error_;
    std::vector<std::thread> workers_;
};

}  // namespace vkphong::capture
