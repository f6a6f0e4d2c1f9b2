// Python arguments turned into the capture library's requests, each checked with a
// TypeError (wrong type) or ValueError (bad value) that names the argument, before
// anything renders. The words (shading, interpolation, term, color) and the camera's
// vectors are then checked by the library itself, with the CLI's messages.
#pragma once

#include "capture/capture_session.h"

#include <pybind11/pybind11.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace vkphong::python {

namespace py = pybind11;

// An int >= 1 (bool refused): width, height, samples.
uint32_t positiveInt(py::handle value, const char* name);
// A float (an int accepted, bool refused); finite.
float number(py::handle value, const char* name);
// A str or an os.PathLike; None: empty.
std::string pathArgument(py::handle value, const char* name);
// A str; None: `fallback`.
std::string word(py::handle value, const char* name, const std::string& fallback);

// The keywords render() and frames() share, as Python gave them.
struct Keywords {
    py::object set, time, camera, fit, shading, interpolation, term, vert, frag, color;
};

// ... as a request, and the values `set` gives (in dict order).
struct RenderArguments {
    capture::FrameRequest request;
    float time = 0.0f;
    std::vector<std::pair<std::string, float>> set;
};
RenderArguments renderArguments(const capture::LoadedScene& scene, const Keywords& keywords);

// `set`-like dicts: names the scene has, finite numbers; `name` is the argument's.
std::vector<std::pair<std::string, float>> parameterValues(const capture::LoadedScene& scene, py::handle values,
                                                           const std::string& name);

// outputs=("color", "depth", "ids"): which the caller asked for.
struct Outputs {
    bool color = false, depth = false, ids = false;
    bool instruments() const { return depth || ids; }
};
Outputs outputsArgument(py::handle value);

}  // namespace vkphong::python
