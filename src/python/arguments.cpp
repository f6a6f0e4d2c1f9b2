#include "arguments.h"

#include "capture/errors.h"
#include "capture/inspect.h"

#include <cmath>
#include <string_view>

namespace vkphong::python {
namespace {

std::string typeName(py::handle value) { return py::str(py::type::handle_of(value).attr("__name__")); }

[[noreturn]] void wrongType(const std::string& name, const char* expected, py::handle value) {
    throw py::type_error(name + ": expected " + expected + ", got " + typeName(value));
}

bool isNumber(py::handle value) {
    return !py::isinstance<py::bool_>(value) && (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value));
}

float finiteNumber(py::handle value, const std::string& name) {
    if (!isNumber(value)) wrongType(name, "a number", value);
    const double x = value.cast<double>();
    if (!std::isfinite(x)) throw py::value_error(name + ": must be a finite number, got " + std::string(py::repr(value)));
    return static_cast<float>(x);
}

// "X,Y,Z" as the camera options take it, from a sequence of three numbers.
std::string vectorText(py::handle value, const std::string& name) {
    if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value))
        wrongType(name, "a sequence of 3 numbers", value);
    const py::sequence items = py::reinterpret_borrow<py::sequence>(value);
    if (items.size() != 3)
        throw py::value_error(name + ": expected 3 numbers (x, y, z), got " + std::to_string(items.size()));
    std::string text;
    for (std::size_t i = 0; i < 3; ++i)
        text.append(i ? "," : "").append(capture::shortestFloat(finiteNumber(items[i], name)));
    return text;
}

void cameraArgument(py::handle value, capture::RenderOptions& options) {
    if (value.is_none()) return;
    if (!py::isinstance<py::dict>(value)) wrongType("camera", "a dict", value);
    for (const auto& [key, item] : py::reinterpret_borrow<py::dict>(value)) {
        const std::string k = py::isinstance<py::str>(key) ? key.cast<std::string>() : std::string(py::repr(key));
        const std::string name = "camera['" + k + "']";
        if (k == "eye") options.eye = vectorText(item, name);
        else if (k == "center") options.center = vectorText(item, name);
        else if (k == "up") options.up = vectorText(item, name);
        else if (k == "fovy") options.fovy = finiteNumber(item, name);
        else if (k == "ortho") options.ortho = finiteNumber(item, name);
        else throw py::value_error("camera: unknown key " + std::string(py::repr(key)) + " (eye, center, up, fovy, ortho)");
    }
}

}  // namespace

uint32_t positiveInt(py::handle value, const char* name) {
    if (py::isinstance<py::bool_>(value) || !py::isinstance<py::int_>(value)) wrongType(name, "an int", value);
    const long long n = value.cast<long long>();
    if (n < 1 || n > 65535)
        throw py::value_error(std::string(name) + ": must be a positive integer (at most 65535), got " + std::to_string(n));
    return static_cast<uint32_t>(n);
}

float number(py::handle value, const char* name) { return finiteNumber(value, name); }

std::string pathArgument(py::handle value, const char* name) {
    if (value.is_none()) return {};
    if (py::isinstance<py::str>(value)) return value.cast<std::string>();
    if (py::hasattr(value, "__fspath__")) return py::str(value.attr("__fspath__")());
    wrongType(name, "a path (str or os.PathLike)", value);
}

std::string word(py::handle value, const char* name, const std::string& fallback) {
    if (value.is_none()) return fallback;
    if (!py::isinstance<py::str>(value)) wrongType(name, "a str", value);
    return value.cast<std::string>();
}

std::vector<std::pair<std::string, float>> parameterValues(const capture::LoadedScene& scene, py::handle values,
                                                           const std::string& name) {
    std::vector<std::pair<std::string, float>> out;
    if (values.is_none()) return out;
    if (!py::isinstance<py::dict>(values)) wrongType(name, "a dict of parameter names to numbers", values);
    for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(values)) {
        if (!py::isinstance<py::str>(key)) wrongType(name + " key", "a str", key);
        const std::string parameter = key.cast<std::string>();
        bool known = false;
        std::string names;
        for (const scene::Parameter& p : scene.scene.parameters) {
            known = known || p.name == parameter;
            names.append(names.empty() ? "" : ", ").append(p.name);
        }
        if (!known)
            throw py::value_error(name + ": no parameter \"" + parameter + "\"; " +
                                  (names.empty() ? std::string("the scene has none") : "the scene has " + names));
        out.emplace_back(parameter, finiteNumber(value, name + "['" + parameter + "']"));
    }
    return out;
}

RenderArguments renderArguments(const capture::LoadedScene& scene, const Keywords& k) {
    RenderArguments args;
    capture::RenderOptions& o = args.request.options;
    o.scene = scene.scene.file;
    o.shading = word(k.shading, "shading", o.shading);
    o.interpolation = word(k.interpolation, "interpolation", o.interpolation);
    o.term = word(k.term, "term", o.term);
    o.color = word(k.color, "color", "");
    o.vert = pathArgument(k.vert, "vert");
    o.frag = pathArgument(k.frag, "frag");
    if (!k.fit.is_none() && !py::isinstance<py::bool_>(k.fit)) wrongType("fit", "a bool", k.fit);
    o.fit = !k.fit.is_none() && k.fit.cast<bool>();
    args.time = k.time.is_none() ? 0.0f : finiteNumber(k.time, "time");
    o.time = args.time;
    cameraArgument(k.camera, o);
    args.set = parameterValues(scene, k.set, "set");
    // The words, checked now with the library's own messages, before anything renders.
    capture::shadingFromOptions(o);
    return args;
}

Outputs outputsArgument(py::handle value) {
    if (py::isinstance<py::str>(value)) value = py::make_tuple(value);  // outputs="depth"
    if (!py::isinstance<py::sequence>(value)) wrongType("outputs", "a sequence of \"color\", \"depth\", \"ids\"", value);
    Outputs outputs;
    for (py::handle item : py::reinterpret_borrow<py::sequence>(value)) {
        if (!py::isinstance<py::str>(item)) wrongType("outputs item", "a str", item);
        const std::string name = item.cast<std::string>();
        if (name == "color") outputs.color = true;
        else if (name == "depth") outputs.depth = true;
        else if (name == "ids") outputs.ids = true;
        else throw py::value_error("outputs: unknown output \"" + name + "\" (color, depth, ids)");
    }
    if (!outputs.color && !outputs.instruments()) throw py::value_error("outputs: none asked for (color, depth, ids)");
    return outputs;
}

}  // namespace vkphong::python
