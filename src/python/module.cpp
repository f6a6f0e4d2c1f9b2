// The `vkphong` Python module (docs/python.md): scenes rendered into NumPy arrays by the
// capture library the command line uses, with its checks, messages and pixels.
#include "bindings.h"

#include "capture/field_text.h"

namespace vkphong::python {
namespace {

// Messages name the request's fields by the Python keywords ("set theta=...: clamped",
// "camera['eye'] 1,2: ..."), where the command line says "--set" and "--eye".
std::string pythonField(capture::Field field) {
    using capture::Field;
    switch (field) {
    case Field::Assignments: return "set";
    case Field::GltfCamera: return "gltf_camera";
    case Field::Eye: return "camera['eye']";
    case Field::Center: return "camera['center']";
    case Field::Up: return "camera['up']";
    case Field::Fovy: return "camera['fovy']";
    case Field::Ortho: return "camera['ortho']";
    case Field::Sweeps: return "sweep";
    case Field::Pixel: return "probe";
    default: return capture::fieldName(field);
    }
}

}  // namespace

std::vector<std::string> commandLine() {
    std::vector<std::string> words;
    for (py::handle word : py::module_::import("sys").attr("orig_argv")) words.push_back(py::str(word));
    return words;
}

py::object fromJson(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

void warnAll(const std::vector<std::string>& notes) {
    if (notes.empty()) return;
    const py::object warn = py::module_::import("warnings").attr("warn");
    for (const std::string& note : notes) warn(note, py::module_::import("builtins").attr("UserWarning"), 2);
}

}  // namespace vkphong::python

PYBIND11_MODULE(vkphong, m) {
    using namespace vkphong::python;
    m.doc() = "vkphong: scenes of the lecture's hierarchical models and Phong lighting rendered headlessly on "
              "Vulkan into NumPy arrays, with the same pixels as `vkphong capture` (docs/python.md).";
    vkphong::capture::showFieldsAs(pythonField);
    bindErrors(m);
    bindScene(m);
    bindRenderer(m);
    bindFrames(m);
    bindCompare(m);
}
