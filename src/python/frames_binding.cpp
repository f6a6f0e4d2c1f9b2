// Renderer.frames(): a batch's frames as an iterator of (index, values, arrays), in the
// command line's frame order (docs/cli.md, "Additions": --sweep, --frames, --params,
// --shard), pipelined as the batch is: the device renders the next frame while Python
// holds this one.
#include "arguments.h"
#include "bindings.h"

#include "capture/batch/frame_plan.h"
#include "capture/batch/shard.h"

namespace vkphong::python {
namespace {

// Every frame of the request: its pose is set='s values, then its own (a sweep's or a
// frames range's, computed per index as the batch computes them, or a params dict's).
struct Frames {
    std::optional<batch::FramePlan> plan;
    std::vector<capture::FramePose> listed;  // params=
    std::vector<std::pair<std::string, float>> set;

    std::size_t count() const { return plan ? plan->count() : listed.size(); }
    capture::FramePose at(std::size_t index) const {
        capture::FramePose own = listed.empty() ? capture::FramePose{} : listed.at(index);
        if (plan) {
            batch::FrameSpec spec = plan->frame(index);
            own = {spec.time, std::move(spec.values)};
        }
        capture::FramePose whole{own.time, set};
        whole.values.insert(whole.values.end(), own.values.begin(), own.values.end());
        return whole;
    }
};

std::vector<batch::Sweep> sweepArgument(py::handle value) {
    std::vector<batch::Sweep> sweeps;
    if (value.is_none()) return sweeps;
    if (!py::isinstance<py::dict>(value)) throw py::type_error("sweep: expected a dict of name: (start, stop, count)");
    for (const auto& [key, range] : py::reinterpret_borrow<py::dict>(value)) {
        const std::string name = py::str(key);
        const std::string field = "sweep['" + name + "']";
        if (!py::isinstance<py::sequence>(range) || py::len(range) != 3)
            throw py::type_error(field + ": expected (start, stop, count)");
        const py::sequence r = py::reinterpret_borrow<py::sequence>(range);
        sweeps.push_back({name, number(r[0], field.c_str()), number(r[1], field.c_str()),
                          positiveInt(r[2], (field + " count").c_str())});
    }
    return sweeps;
}

std::optional<batch::FrameRange> rangeArgument(py::handle value) {
    if (value.is_none()) return std::nullopt;
    if (!py::isinstance<py::sequence>(value) || py::len(value) != 2) throw py::type_error("frames: expected (first, last)");
    const py::sequence r = py::reinterpret_borrow<py::sequence>(value);
    for (py::handle end : r)
        if (py::isinstance<py::bool_>(end) || !py::isinstance<py::int_>(end))
            throw py::type_error("frames: expected (first, last), two ints");
    const batch::FrameRange range{r[0].cast<int64_t>(), r[1].cast<int64_t>()};
    if (range.first < 0 || range.last < range.first)
        throw py::value_error("frames: (" + std::to_string(range.first) + ", " + std::to_string(range.last) +
                              "): expected 0 <= first <= last");
    return range;
}

// params=[{...}, ...]: one frame per dict, "time" its clock (else time=).
std::vector<capture::FramePose> paramsArgument(const capture::LoadedScene& scene, py::handle value, float time) {
    if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value) || py::isinstance<py::dict>(value))
        throw py::type_error("params: expected a list of dicts");
    std::vector<capture::FramePose> poses;
    std::size_t i = 0;
    for (py::handle item : py::reinterpret_borrow<py::sequence>(value)) {
        const std::string name = "params[" + std::to_string(i++) + "]";
        if (!py::isinstance<py::dict>(item)) throw py::type_error(name + ": expected a dict");
        py::dict values = py::reinterpret_borrow<py::dict>(item).attr("copy")();
        capture::FramePose pose{time, {}};
        if (values.contains("time")) pose.time = number(values.attr("pop")("time"), (name + "['time']").c_str());
        pose.values = parameterValues(scene, values, name);
        poses.push_back(std::move(pose));
    }
    return poses;
}

std::vector<std::string> parameterNames(const scene::Scene& scene) {
    std::vector<std::string> names;
    for (const scene::Parameter& p : scene.parameters) names.push_back(p.name);
    return names;
}

std::shared_ptr<const Frames> framesOf(const capture::LoadedScene& scene, const RenderArguments& args,
                                       py::handle sweep, py::handle range, py::handle fps, py::handle params) {
    const bool listed = !params.is_none();
    if (listed && (!sweep.is_none() || !range.is_none()))
        throw py::value_error("params: not with sweep or frames (as --params is not with --sweep or --frames)");
    if (!listed && sweep.is_none() && range.is_none()) throw py::value_error("frames(): give sweep, frames or params");
    auto frames = std::make_shared<Frames>();
    frames->set = args.set;
    if (listed) {
        frames->listed = paramsArgument(scene, params, args.time);
    } else {
        const batch::BatchRequest request{rangeArgument(range), number(fps, "fps"), sweepArgument(sweep), {}, args.time};
        frames->plan.emplace(request, parameterNames(scene.scene));
    }
    return frames;
}

batch::IndexRange shardArgument(py::handle value, std::size_t total) {
    if (value.is_none()) return {0, total};
    if (!py::isinstance<py::sequence>(value) || py::len(value) != 2) throw py::type_error("shard: expected (index, count)");
    const py::sequence s = py::reinterpret_borrow<py::sequence>(value);
    const uint32_t count = positiveInt(s[1], "shard count");
    if (py::isinstance<py::bool_>(s[0]) || !py::isinstance<py::int_>(s[0])) throw py::type_error("shard index: expected an int");
    const long long index = s[0].cast<long long>();
    if (index < 0 || index >= count)
        throw py::value_error("shard: (" + std::to_string(index) + ", " + std::to_string(count) +
                              "): expected 0 <= index < count");
    return batch::shardRange({static_cast<uint32_t>(index), count}, total);
}

// The iterator Renderer.frames() returns.
class FrameIterator {
public:
    FrameIterator(py::object renderer, std::unique_ptr<capture::FrameStream> stream, std::size_t setCount,
                  Outputs outputs)
        : renderer_(std::move(renderer)), stream_(std::move(stream)), setCount_(setCount), outputs_(outputs) {}

    py::tuple next() {
        if (!stream_) throw py::stop_iteration();
        std::optional<capture::FrameStream::Frame> frame;
        {
            py::gil_scoped_release release;
            frame = stream_->next();
        }
        if (!frame) {
            close();
            throw py::stop_iteration();
        }
        PyRenderer& r = renderer_.cast<PyRenderer&>();
        keepLast(r, frame->frame, outputs_);
        py::dict values;
        for (std::size_t i = setCount_; i < frame->pose.values.size(); ++i)
            values[py::str(frame->pose.values[i].first)] = frame->pose.values[i].second;
        values["time"] = frame->pose.time;
        const capture::SessionOptions& o = r.session->options();
        return py::make_tuple(frame->index, values, frameArrays(frame->frame, o.width, o.height, outputs_));
    }

    // Waits for the frames in flight and lets the renderer render again.
    void close() {
        py::gil_scoped_release release;
        stream_.reset();
    }

private:
    py::object renderer_;  // kept alive: the stream renders on its session
    std::unique_ptr<capture::FrameStream> stream_;
    std::size_t setCount_;
    Outputs outputs_;
};

FrameIterator frames(py::object self, const PyScene& scene, const Keywords& keywords, py::handle sweep,
                     py::handle range, py::handle fps, py::handle params, py::handle shard, py::handle outputsValue) {
    RenderArguments args = renderArguments(*scene.loaded, keywords);
    args.request.options.gltfCamera = scene.gltfCamera;
    const Outputs outputs = outputsArgument(outputsValue);
    args.request.instruments = outputs.instruments();
    args.request.commandLine = commandLine();
    const std::shared_ptr<const Frames> all = framesOf(*scene.loaded, args, sweep, range, fps, params);
    const batch::IndexRange part = shardArgument(shard, all->count());
    PyRenderer& r = self.cast<PyRenderer&>();
    std::unique_ptr<capture::FrameStream> stream = r.session->stream(
        scene.loaded, args.request, [all](std::size_t index) { return all->at(index); }, part.first, part.end);
    return FrameIterator(std::move(self), std::move(stream), all->set.size(), outputs);
}

const char* kFramesDoc =
    "frames(scene, sweep=None, frames=None, fps=24.0, params=None, shard=None, **render keywords) -> iterator\n\n"
    "The frames of a batch, in `vkphong capture`'s frame order, as (index, values, arrays):\n"
    "  sweep={'theta': (start, stop, count), ...}: --sweep NAME=START:STOP:COUNT, their product, the last "
    "varying fastest\n"
    "  frames=(first, last), fps: --frames A:B --fps F, animation frames at time index / fps\n"
    "  params=[{'theta': 10, 'time': 0.5}, ...]: --params FILE.jsonl, one frame per dict\n"
    "  shard=(i, n): --shard I/N, frames floor(i T / n) .. floor((i + 1) T / n) - 1 of the T\n"
    "index is the frame's number in the whole batch, values the values it sets and its 'time', arrays as "
    "render() returns them; set=, camera= and the other render() keywords apply to every frame. The next "
    "frame renders while Python holds this one. While the iterator runs, the renderer renders nothing else: "
    "exhaust it or call its close().";

}  // namespace

void bindFrames(py::module_& m) {
    py::class_<FrameIterator>(m, "FrameIterator", "The iterator of Renderer.frames().")
        .def("__iter__", [](py::object self) { return self; })
        .def("__next__", &FrameIterator::next)
        .def("close", &FrameIterator::close, "Stops the stream: the frames in flight are waited for and dropped.");
    py::object renderer = m.attr("Renderer");
    renderer.attr("frames") = py::cpp_function(
        [](py::object self, const PyScene& scene, py::object sweep, py::object range, py::object fps,
           py::object params, py::object shard, py::object set, py::object time, py::object camera, py::object fit,
           py::object shading, py::object interpolation, py::object term, py::object vert, py::object frag,
           py::object color, py::object outputs) {
            return frames(std::move(self), scene, {set, time, camera, fit, shading, interpolation, term, vert, frag, color},
                          sweep, range, fps, params, shard, outputs);
        },
        py::name("frames"), py::is_method(renderer), py::arg("scene"), py::kw_only(), py::arg("sweep") = py::none(),
        py::arg("frames") = py::none(), py::arg("fps") = 24.0, py::arg("params") = py::none(),
        py::arg("shard") = py::none(), py::arg("set") = py::none(), py::arg("time") = 0.0,
        py::arg("camera") = py::none(), py::arg("fit") = false, py::arg("shading") = "diffuse",
        py::arg("interpolation") = "phong", py::arg("term") = "all", py::arg("vert") = py::none(),
        py::arg("frag") = py::none(), py::arg("color") = py::none(), py::arg("outputs") = py::make_tuple("color"),
        kFramesDoc);
}

}  // namespace vkphong::python
