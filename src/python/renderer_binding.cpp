// vkphong.Renderer: one Vulkan instance and device for its lifetime; render() draws a
// scene as `vkphong capture` would and returns its arrays; probe() reports a pixel of
// the last render as `vkphong probe` does.
#include "arguments.h"
#include "bindings.h"

#include "capture/probe.h"

namespace vkphong::python {
namespace {

std::unique_ptr<PyRenderer> makeRenderer(py::handle width, py::handle height, py::handle samples, py::handle device,
                                         py::handle validate) {
    capture::SessionOptions options;
    options.width = positiveInt(width, "width");
    options.height = positiveInt(height, "height");
    options.samples = positiveInt(samples, "samples");
    // --device takes whole words of a name or an index: device="llvmpipe" or device=0.
    if (py::isinstance<py::int_>(device) && !py::isinstance<py::bool_>(device)) options.device = py::str(device);
    else options.device = word(device, "device", "");
    if (!py::isinstance<py::bool_>(validate)) throw py::type_error("validate: expected a bool");
    options.validate = validate.cast<bool>();
    auto renderer = std::make_unique<PyRenderer>();
    py::gil_scoped_release release;
    renderer->session = std::make_unique<capture::CaptureSession>(options);
    return renderer;
}

py::dict render(PyRenderer& self, const PyScene& scene, const Keywords& keywords, py::handle outputsValue) {
    RenderArguments args = renderArguments(*scene.loaded, keywords);
    args.request.options.gltfCamera = scene.gltfCamera;
    const Outputs outputs = outputsArgument(outputsValue);
    args.request.instruments = outputs.instruments();
    args.request.commandLine = commandLine();
    capture::MemoryFrame frame;
    {
        py::gil_scoped_release release;
        frame = self.session->render(scene.loaded, args.request, {args.time, args.set});
    }
    keepLast(self, frame, outputs);
    const capture::SessionOptions& o = self.session->options();
    return frameArrays(frame, o.width, o.height, outputs);
}

uint32_t pixelCoordinate(py::handle value, const char* name) {
    if (py::isinstance<py::bool_>(value) || !py::isinstance<py::int_>(value))
        throw py::type_error(std::string(name) + ": expected an int");
    const long long n = value.cast<long long>();
    if (n < 0) throw py::value_error(std::string(name) + ": must be 0 or more, got " + std::to_string(n));
    return static_cast<uint32_t>(std::min<long long>(n, UINT32_MAX));
}

py::object probe(PyRenderer& self, py::handle x, py::handle y) {
    const uint32_t px = pixelCoordinate(x, "x"), py_ = pixelCoordinate(y, "y");
    capture::ProbeReport report;
    {
        py::gil_scoped_release release;
        report = self.session->probe(px, py_);
    }
    return fromJson(capture::probeJson(report));
}

const char* kRenderDoc =
    "render(scene, set=None, time=0.0, camera=None, fit=False, shading='diffuse', interpolation='phong', "
    "term='all', vert=None, frag=None, color=None, outputs=('color',)) -> dict\n\n"
    "One frame of `scene` (a vkphong.Scene), drawn as `vkphong capture` draws it with the same options:\n"
    "  set: {name: value} as --set NAME=VALUE (clamped to the parameter's range, with a warning)\n"
    "  time: the animation's clock in seconds (--time)\n"
    "  camera: {'eye': (x, y, z), 'center': ..., 'up': ..., 'fovy': degrees} or {'ortho': height, ...}: "
    "--eye, --center, --up, --fovy, --ortho\n"
    "  fit: frame what the scene draws from the camera's direction (--fit)\n"
    "  shading: emissive, ambient, diffuse, phong, blinn; interpolation: flat, gouraud, phong; term: all, ke, "
    "ambient, diffuse, specular; color: linear or srgb (default the scene's)\n"
    "  vert, frag: shader files compiled in place of the built-in pair (--vert, --frag)\n"
    "  outputs: any of 'color', 'depth', 'ids'\n"
    "Returns {'color': (H, W, 4) uint8, top row first, the bytes capture writes; 'depth': (H, W) float32, "
    "eye-space depth along the view axis, NaN for background; 'ids': (H, W) uint16, the draw index + 1, 0 for "
    "background, named by r.last_legend}, with only the outputs asked for. The arrays are new and Python's "
    "own. The GIL is released while the device renders.";

}  // namespace

void bindRenderer(py::module_& m) {
    py::class_<PyRenderer>(m, "Renderer",
                           "Renderer(width, height, samples=1, device=None, validate=False)\n\n"
                           "A Vulkan instance and device kept for the object's lifetime, rendering width x height "
                           "images with `samples` samples per pixel (--samples). device: whole words of a device's "
                           "name (a str) or its index (an int) (--device); validate: the validation layer (also on with "
                           "VKPHONG_VALIDATION=1), each frame then raising vkphong.ValidationError if it reported "
                           "anything. One Renderer per thread: two in two threads render independently.")
        .def(py::init(&makeRenderer), py::arg("width"), py::arg("height"), py::arg("samples") = 1,
             py::arg("device") = py::none(), py::arg("validate") = false)
        .def(
            "render",
            [](PyRenderer& self, const PyScene& scene, py::object set, py::object time, py::object camera,
               py::object fit, py::object shading, py::object interpolation, py::object term, py::object vert,
               py::object frag, py::object color, py::object outputs) {
                return render(self, scene,
                              {set, time, camera, fit, shading, interpolation, term, vert, frag, color}, outputs);
            },
            py::arg("scene"), py::kw_only(), py::arg("set") = py::none(), py::arg("time") = 0.0,
            py::arg("camera") = py::none(), py::arg("fit") = false, py::arg("shading") = "diffuse",
            py::arg("interpolation") = "phong", py::arg("term") = "all", py::arg("vert") = py::none(),
            py::arg("frag") = py::none(), py::arg("color") = py::none(),
            py::arg("outputs") = py::make_tuple("color"), kRenderDoc)
        .def("probe", &probe, py::arg("x"), py::arg("y"),
             "probe(x, y) -> dict\n\nWhat made pixel (x, y) (0, 0 the top left) of the last render() its colour: "
             "the dict `vkphong probe SCENE --pixel X,Y` prints as JSON (the draw, P, N, each term of "
             "I = ke + ka La + sum(kd Ld max(0, L.N) + specular), the 8-bit value). The frame is rendered again "
             "with the instruments on; the built-in shaders only, not with interpolation='gouraud'.")
        .def_readonly("last_legend", &PyRenderer::lastLegend,
                      "The ID legend of the last frame with 'ids' in its outputs ({'background': 0, 'ids': [{'index': "
                      "1, 'draw': 0, 'node': ..., 'mesh': ..., 'material': ...}, ...]}), else None.")
        .def_readonly("last_metadata", &PyRenderer::lastMetadata,
                      "The provenance of the last frame: the tEXt chunks `vkphong capture` writes into its PNG "
                      "(Software, vkphong.scene-sha256, vkphong.parameters, vkphong.time, vkphong.shading, "
                      "vkphong.device, vkphong.driver, vkphong.command: here the Python process's command line).")
        .def_property_readonly("width", [](const PyRenderer& r) { return r.session->options().width; })
        .def_property_readonly("height", [](const PyRenderer& r) { return r.session->options().height; })
        .def_property_readonly("samples", [](const PyRenderer& r) { return r.session->options().samples; })
        .def_property_readonly("device_name", [](const PyRenderer& r) { return r.session->deviceName(); })
        .def_property_readonly("driver", [](const PyRenderer& r) { return r.session->driver(); });
}

}  // namespace vkphong::python
