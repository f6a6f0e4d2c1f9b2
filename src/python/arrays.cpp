// Frames as NumPy arrays: fresh arrays that Python owns. The colour array takes over the
// frame's own buffer (no copy); depth and ids are made from the instrument image.
#include "arguments.h"
#include "bindings.h"

#include <bit>
#include <cmath>
#include <limits>

namespace vkphong::python {
namespace {

// An array over `data`, which the array then owns (freed with its last reference).
template <typename T>
py::array_t<T> owning(std::vector<T>&& data, std::vector<py::ssize_t> shape) {
    auto* held = new std::vector<T>(std::move(data));
    py::capsule owner(held, [](void* p) { delete static_cast<std::vector<T>*>(p); });
    return py::array_t<T>(shape, held->data(), owner);
}

// Eye-space depth, NaN where no draw covers the pixel.
std::vector<float> depthOf(const std::vector<glm::uvec2>& instruments) {
    std::vector<float> depth(instruments.size());
    for (std::size_t i = 0; i < instruments.size(); ++i)
        depth[i] = instruments[i].x == 0 ? std::numeric_limits<float>::quiet_NaN() : std::bit_cast<float>(instruments[i].y);
    return depth;
}

// The draw index + 1, 0 for background: the ID image's samples (capture::idSamples).
std::vector<uint16_t> idsOf(const std::vector<glm::uvec2>& instruments) {
    std::vector<uint16_t> ids(instruments.size());
    for (std::size_t i = 0; i < instruments.size(); ++i) ids[i] = static_cast<uint16_t>(instruments[i].x);
    return ids;
}

}  // namespace

py::dict frameArrays(capture::MemoryFrame& frame, uint32_t width, uint32_t height, const Outputs& outputs) {
    const py::ssize_t h = height, w = width;
    py::dict arrays;
    if (outputs.color) arrays["color"] = owning(std::move(frame.rgba), {h, w, 4});
    if (outputs.depth) arrays["depth"] = owning(depthOf(frame.instruments), {h, w});
    if (outputs.ids) arrays["ids"] = owning(idsOf(frame.instruments), {h, w});
    return arrays;
}

py::dict metadataDict(const std::vector<image::PngText>& text) {
    py::dict metadata;
    for (const image::PngText& chunk : text) metadata[py::str(chunk.key)] = py::str(chunk.value);
    return metadata;
}

void keepLast(PyRenderer& renderer, const capture::MemoryFrame& frame, const Outputs& outputs) {
    warnAll(frame.notes);
    renderer.lastMetadata = metadataDict(frame.metadata);
    renderer.lastLegend = outputs.ids ? fromJson(frame.legend) : py::object(py::none());
}

}  // namespace vkphong::python
