// The pieces of the `vkphong` Python module (docs/python.md), each bound by its own file,
// and what they share: the Python objects around the capture library's scene and
// session, the exception classes, and the conversions of frames into NumPy arrays.
#pragma once

#include "capture/capture_session.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vkphong::python {

namespace py = pybind11;

// vkphong.load's result: the scene as loaded, shared with the frames that draw it.
struct PyScene {
    std::shared_ptr<const capture::LoadedScene> loaded;
    std::optional<uint32_t> gltfCamera;  // load(gltf_camera=N): the pose's camera
};

// vkphong.Renderer: one session (instance, device, renderer) and what its last frame left.
struct PyRenderer {
    std::unique_ptr<capture::CaptureSession> session;
    py::object lastLegend = py::none();
    py::object lastMetadata = py::none();
};

void bindErrors(py::module_& m);
void bindScene(py::module_& m);
void bindRenderer(py::module_& m);
void bindFrames(py::module_& m);
void bindCompare(py::module_& m);

// The process's command line for vkphong.command: sys.orig_argv.
std::vector<std::string> commandLine();
// json.loads(text).
py::object fromJson(const std::string& text);
// The notes (clamped values, singular transforms) as Python warnings.
void warnAll(const std::vector<std::string>& notes);
// The tEXt chunks as a dict, in file order.
py::dict metadataDict(const std::vector<image::PngText>& text);
// The arrays of a frame the caller asked for: "color", "depth", "ids" (arrays.cpp).
struct Outputs;
py::dict frameArrays(capture::MemoryFrame& frame, uint32_t width, uint32_t height, const Outputs& outputs);
// After a frame: its metadata and legend on the renderer, its notes warned.
void keepLast(PyRenderer& renderer, const capture::MemoryFrame& frame, const Outputs& outputs);

}  // namespace vkphong::python
