// vkphong.load and vkphong.Scene: a scene file or model file loaded once, its parameters,
// camera and animations, and its traversal as `vkphong inspect --format json` gives it.
#include "arguments.h"
#include "bindings.h"

#include "capture/inspect.h"
#include "capture/scene_input.h"
#include "scene/traversal_trace.h"

namespace vkphong::python {
namespace {

py::tuple vec3(const glm::vec3& v) { return py::make_tuple(v.x, v.y, v.z); }

py::dict cameraDict(const scene::Camera& c) {
    const bool ortho = c.projection == scene::Camera::Projection::Orthographic;
    py::dict d;
    d["eye"] = vec3(c.eye);
    d["center"] = vec3(c.center);
    d["up"] = vec3(c.up);
    d["fovy"] = c.fovy;
    d["near"] = c.near;
    d["far"] = c.far;
    d["projection"] = ortho ? "orthographic" : "perspective";
    d["ortho"] = ortho ? py::object(py::float_(c.height)) : py::object(py::none());
    d["fit"] = c.fit;
    return d;
}

py::dict animationDict(const scene::Animation& a) {
    py::dict d;
    d["name"] = a.name;
    d["duration"] = a.duration;
    d["loop"] = a.loop;
    return d;
}

py::object optional(const std::optional<float>& x) { return x ? py::object(py::float_(*x)) : py::object(py::none()); }

std::optional<uint32_t> indexArgument(py::handle value, const char* name) {
    if (value.is_none()) return std::nullopt;
    if (py::isinstance<py::bool_>(value) || !py::isinstance<py::int_>(value))
        throw py::type_error(std::string(name) + ": expected an int, got " +
                             std::string(py::str(py::type::handle_of(value).attr("__name__"))));
    const long long n = value.cast<long long>();
    if (n < 0) throw py::value_error(std::string(name) + ": must be 0 or more, got " + std::to_string(n));
    return static_cast<uint32_t>(n);
}

PyScene load(py::handle path, py::handle animation, py::handle gltfCamera) {
    capture::RenderOptions options;
    options.scene = pathArgument(path, "path");
    if (options.scene.empty()) throw py::value_error("path: a scene or model file is required");
    options.animation = indexArgument(animation, "animation");
    PyScene scene{nullptr, indexArgument(gltfCamera, "gltf_camera")};
    {
        py::gil_scoped_release release;
        scene.loaded = std::make_shared<const capture::LoadedScene>(capture::loadSessionScene(options));
    }
    // The pose's camera is checked now, as capture checks it before rendering: a glTF camera
    // the model does not have is refused by load, not by the first render.
    options.gltfCamera = scene.gltfCamera;
    scene::Pose pose;
    capture::applyOverrides(options, scene.loaded->scene, 0.0f, {}, pose);
    warnAll(scene.loaded->scene.loadWarnings);
    return scene;
}

py::object inspect(const PyScene& self, py::handle set, py::handle time, py::handle animation) {
    capture::RenderOptions options;
    options.scene = self.loaded->scene.file;
    options.gltfCamera = self.gltfCamera;
    options.animation = indexArgument(animation, "animation");
    // Another of the model's animations than load() chose: the file is read again with it,
    // as `vkphong inspect --animation N` reads it.
    const capture::LoadedScene again =
        options.animation ? capture::loadSessionScene(options) : capture::LoadedScene{};
    const capture::LoadedScene& loaded = options.animation ? again : *self.loaded;
    const float t = time.is_none() ? 0.0f : number(time, "time");
    scene::Pose pose;
    warnAll(capture::applyOverrides(options, loaded.scene, t, parameterValues(loaded, set, "set"), pose));
    const scene::Trace trace = scene::traceTraversal(loaded.scene, pose.parameters);
    return fromJson(capture::inspectJson({loaded.scene, pose, trace}));
}

py::list parameters(const PyScene& self) {
    const py::object parameter = py::module_::import("vkphong").attr("Parameter");
    py::list list;
    for (const scene::Parameter& p : self.loaded->scene.parameters)
        list.append(parameter(p.name, p.value, optional(p.min), optional(p.max)));
    return list;
}

py::list animations(const PyScene& self) {
    const scene::Scene& s = self.loaded->scene;
    py::list list;
    if (!s.modelAnimations.empty()) {
        for (const scene::Animation& a : s.modelAnimations) list.append(animationDict(a));
    } else if (s.animation) {
        list.append(animationDict(*s.animation));
    }
    return list;
}

}  // namespace

void bindScene(py::module_& m) {
    m.attr("Parameter") = py::module_::import("collections").attr("namedtuple")("Parameter", "name value min max");
    m.attr("Parameter").attr("__doc__") = "A scene parameter: its name, the file's value, its min and max (None "
                                          "where the file sets none).";
    m.attr("Parameter").attr("__module__") = "vkphong";
    py::class_<PyScene>(m, "Scene",
                        "A scene file or model file as loaded by vkphong.load(), to be rendered many times. "
                        "Its meshes stay in memory; each Renderer uploads them once.")
        .def_property_readonly(
            "path", [](const PyScene& s) { return s.loaded->scene.file.string(); }, "The file as given to load().")
        .def_property_readonly("parameters", &parameters,
                               "The scene's parameters in file order, each a vkphong.Parameter(name, value, min, max).")
        .def_property_readonly(
            "camera", [](const PyScene& s) { return cameraDict(s.loaded->scene.camera); },
            "The file's camera: eye, center, up, fovy, near, far, projection, ortho (the view's height, or "
            "None for perspective), fit.")
        .def_property_readonly("animations", &animations,
                               "The animations: a model's glTF animations, or the scene file's own; each a dict of "
                               "name, duration (seconds) and loop.")
        .def("inspect", &inspect, py::arg("set") = py::none(), py::arg("time") = py::none(),
             py::arg("animation") = py::none(),
             "inspect(set=None, time=None, animation=None) -> dict\n\n"
             "The traversal at a pose, without rendering: the dict `vkphong inspect SCENE --format json` prints "
             "({\"draws\": [...], ...}), with set= and time= as render() takes them; animation=N plays the "
             "model's glTF animation N (--animation N) instead of the one load() chose.")
        .def("__repr__", [](const PyScene& s) {
            return "<vkphong.Scene " + s.loaded->scene.file.string() + ": " +
                   std::to_string(s.loaded->scene.parameters.size()) + " parameters>";
        });
    m.def("load", &load, py::arg("path"), py::arg("animation") = py::none(), py::arg("gltf_camera") = py::none(),
          "load(path, animation=None, gltf_camera=None) -> Scene\n\n"
          "A scene file (.json) or a model file (.gltf, .glb, .obj), checked as `vkphong capture` checks it: a "
          "missing or broken file raises vkphong.SceneError with the command line's message. animation=N picks "
          "a model's glTF animation (--animation N), gltf_camera=N its camera N (--gltf-camera N). Load "
          "warnings are Python warnings.");
}

}  // namespace vkphong::python
