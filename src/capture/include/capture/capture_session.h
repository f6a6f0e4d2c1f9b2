// Frames rendered into memory instead of files, for a program that embeds the capture
// library (the Python module, docs/python.md): one instance and device for the session's
// life, each frame made as `vkphong capture` makes it (the same scene loading, overrides,
// renderer and pixels) and its bytes handed back. A batch's frames come from a
// FrameStream, pipelined as the batch is: the device renders the next frame while the
// caller holds this one.
#pragma once

#include "capture/probe.h"
#include "capture/render_options.h"

#include "image/png_file.h"
#include "scene/pose.h"
#include "scene/scene.h"
#include "scenefile/node_paths.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace vkphong::capture {

// What stays for the session's life: the image's size and samples, the device.
struct SessionOptions {
    uint32_t width = 1280, height = 720, samples = 1;
    std::string device;     // as --device: whole words of its name or an index; empty: the first
    bool validate = false;  // the validation layer (also on with VKPHONG_VALIDATION)
};

// A scene loaded once to be rendered many times: the file's Scene with no override (a
// model file's own scene; options.animation chosen), where the file holds each node (for
// the warnings' JSON paths) and the SHA-256 of its bytes (the provenance's).
struct LoadedScene {
    scene::Scene scene;
    scenefile::NodePaths paths;
    std::string sha256;
};
// options.scene and options.animation are read; throws as capture's loading does.
LoadedScene loadSessionScene(const RenderOptions& options);

// One frame's pose on top of the request: the clock and the frame's own values (after
// the request's assignments), as a batch frame has them.
struct FramePose {
    float time = 0.0f;
    std::vector<std::pair<std::string, float>> values;
};

// What a frame is: the scene's options as the command line has them (size, samples and
// device are the session's and not read), whether the instruments run, and the command
// line for the provenance's vkphong.command.
struct FrameRequest {
    RenderOptions options;
    bool instruments = false;
    std::vector<std::string> commandLine;
};

struct MemoryFrame {
    std::vector<uint8_t> rgba;            // RGBA8, top row first: the bytes capture writes
    std::vector<glm::uvec2> instruments;  // with instruments: Capture::readbackInstruments' layout
    std::vector<image::PngText> metadata; // the tEXt chunks capture would write
    std::string legend;                   // with instruments: the ID legend (idLegendJson)
    std::vector<std::string> notes;       // the clamped values' and singular transforms' notes
    float near = 0.0f, far = 1.0f;        // the frame's camera
};

class FrameStream;

class CaptureSession {
public:
    explicit CaptureSession(const SessionOptions& options);
    ~CaptureSession();
    CaptureSession(const CaptureSession&) = delete;
    CaptureSession& operator=(const CaptureSession&) = delete;

    const SessionOptions& options() const { return options_; }
    std::string deviceName() const;
    std::string driver() const;  // metadata.h's driverDescription

    // One frame, waited for. Throws what capture throws for the same options, and
    // ValidationFailed when the layer reported anything while it rendered.
    MemoryFrame render(std::shared_ptr<const LoadedScene> scene, const FrameRequest& request, const FramePose& pose);

    // The frames frameAt(first) .. frameAt(end - 1), in order, on this session's renderer;
    // while the stream lives, render() and another stream are refused (std::logic_error).
    std::unique_ptr<FrameStream> stream(std::shared_ptr<const LoadedScene> scene, const FrameRequest& request,
                                        std::function<FramePose(std::size_t)> frameAt, std::size_t first,
                                        std::size_t end);

    // Pixel (x, y) of the frame render() made last, probed as `vkphong probe` does (it is
    // rendered again with the instruments on). Throws std::logic_error before any render.
    ProbeReport probe(uint32_t x, uint32_t y);

    struct State;  // for FrameStream

private:
    SessionOptions options_;
    std::unique_ptr<State> state_;
};

// The validation layer reported messages while a frame rendered (SessionOptions::validate).
class ValidationFailed : public std::runtime_error {
public:
    explicit ValidationFailed(int messages)
        : std::runtime_error(std::to_string(messages) + " validation messages (the layer's lines are on stderr)") {}
};

class FrameStream {
public:
    struct Frame {
        std::size_t index = 0;
        FramePose pose;
        MemoryFrame frame;
    };
    ~FrameStream();  // waits for the frames in flight
    // The next frame, waited for; none after the last.
    std::optional<Frame> next();

private:
    friend class CaptureSession;
    struct Impl;
    explicit FrameStream(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace vkphong::capture
