// vkphong.compare: do two images agree by docs/cli.md's rule (`vkphong compare`): at most
// a fraction F of the pixels may have a channel differing by more than T.
#include "arguments.h"
#include "bindings.h"

#include "capture/compare.h"
#include "image/image_compare.h"
#include "image/png_read.h"

namespace vkphong::python {
namespace {

// An image as RGBA8 bytes and its size: an (H, W, 4) uint8 array, or a PNG file's pixels.
struct Pixels {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;
};

Pixels pixelsOf(py::handle value, const char* name) {
    if (py::isinstance<py::str>(value) || py::hasattr(value, "__fspath__")) {
        image::DecodedPng png = image::readPng(pathArgument(value, name));
        return {png.width, png.height, std::move(png.rgba)};
    }
    if (!py::isinstance<py::array>(value)) throw py::type_error(std::string(name) + ": expected an array or a PNG path");
    const py::array array = py::reinterpret_borrow<py::array>(value);
    if (!array.dtype().is(py::dtype::of<uint8_t>()) || array.ndim() != 3 || array.shape(2) != 4)
        throw py::value_error(std::string(name) + ": expected an (H, W, 4) uint8 array, got shape " +
                              std::string(py::str(array.attr("shape"))) + " of " + std::string(py::str(array.dtype())));
    const auto contiguous = py::array_t<uint8_t, py::array::c_style | py::array::forcecast>::ensure(array);
    Pixels pixels{uint32_t(array.shape(1)), uint32_t(array.shape(0)), {}};
    pixels.rgba.assign(contiguous.data(), contiguous.data() + contiguous.size());
    return pixels;
}

py::dict compare(py::handle a, py::handle b, py::handle tolerance, py::handle maxFraction) {
    image::CompareRule rule;
    if (py::isinstance<py::bool_>(tolerance) || !py::isinstance<py::int_>(tolerance))
        throw py::type_error("tolerance: expected an int");
    const long long t = tolerance.cast<long long>();
    if (t < 0 || t > 255) throw py::value_error("tolerance: must be 0..255, got " + std::to_string(t));
    rule.tolerance = int(t);
    rule.maxFraction = number(maxFraction, "max_fraction");
    if (rule.maxFraction < 0.0 || rule.maxFraction > 1.0)
        throw py::value_error("max_fraction: must be 0..1, got " + std::to_string(rule.maxFraction));
    const Pixels pa = pixelsOf(a, "a"), pb = pixelsOf(b, "b");
    if (pa.width != pb.width || pa.height != pb.height)
        throw py::value_error("a is " + std::to_string(pa.width) + "x" + std::to_string(pa.height) + ", b is " +
                              std::to_string(pb.width) + "x" + std::to_string(pb.height) + ": not the same size");
    const image::Comparison c = image::compareImages(pa.rgba, pb.rgba, rule);
    py::dict result;
    result["agree"] = c.agree;
    result["pixels"] = c.pixels;
    result["over_tolerance"] = c.overTolerance;
    result["fraction"] = c.fraction;
    result["mean_difference"] = c.meanDifference;
    result["max_difference"] = c.maxDifference;
    result["summary"] = capture::comparisonSummary(c, rule);
    return result;
}

}  // namespace

void bindCompare(py::module_& m) {
    m.def("compare", &compare, py::arg("a"), py::arg("b"), py::arg("tolerance") = 0, py::arg("max_fraction") = 0.0,
          "compare(a, b, tolerance=0, max_fraction=0.0) -> dict\n\n"
          "Whether two images agree by `vkphong compare`'s rule: at most max_fraction of the pixels may have a "
          "channel differing by more than tolerance. a and b are (H, W, 4) uint8 arrays or PNG files. Returns "
          "{'agree', 'pixels', 'over_tolerance', 'fraction', 'mean_difference', 'max_difference', 'summary'}, "
          "summary being the figures the command prints.");
}

}  // namespace vkphong::python
