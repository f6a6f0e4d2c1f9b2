// inspect --format json: the contract's {"draws": [...]} (docs/cli.md, "inspect"), one
// draw a line, with the extras "local" and "parameters", and "max_depth" at the top.
// Numbers are floats written as the shortest text that reads back as the same float.
#include "capture/inspect.h"

#include "scene/draw_names.h"

#include <nlohmann/json.hpp>

namespace vkphong::capture {
namespace {

// Keys in the order written; float numbers, so 0.1f prints "0.1", not its double.
using Json = nlohmann::basic_json<nlohmann::ordered_map, std::vector, std::string, bool, std::int64_t,
                                  std::uint64_t, float>;

template <int N>
Json numbers(const float* values) {
    Json out = Json::array();
    for (int i = 0; i < N; ++i) out.push_back(values[i] == 0.0f ? 0.0f : values[i]);  // no "-0.0"
    return out;
}
Json numbers(const glm::mat4& m) { return numbers<16>(&m[0][0]); }  // glm stores column-major
Json numbers(const glm::mat3& m) { return numbers<9>(&m[0][0]); }

// On one line; a name that is not UTF-8 (an OBJ's path) has its bad bytes replaced.
std::string dumped(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

Json parameterValues(const Inspected& in, const std::vector<std::uint32_t>& read) {
    Json out = Json::object();
    for (const std::uint32_t p : read) out[in.scene.parameters.at(p).name] = in.pose.parameters.at(p);
    return out;
}

Json drawJson(const Inspected& in, const std::vector<std::string>& paths, const scene::TraceEvent& e) {
    const scene::DrawNames names = scene::drawNames(in.scene, paths, e.draw);
    const float det = glm::determinant(glm::mat3(e.draw.model));
    return Json{{"node", names.node},
                {"geometry", names.geometry},
                {"mesh", names.mesh},
                {"material", names.material},
                {"depth", e.depth},
                {"model", numbers(e.draw.model)},
                {"normal_matrix", numbers(e.draw.normal)},
                {"determinant", det == 0.0f ? 0.0f : det},
                {"local", numbers(e.local)},
                {"parameters", parameterValues(in, e.parameters)}};
}

}  // namespace

std::string inspectJson(const Inspected& in) {
    const std::vector<std::string> paths = scene::nodePaths(in.scene.root);
    std::string text = "{\"draws\": [";
    bool first = true;
    for (const scene::TraceEvent& e : in.trace.events) {
        if (e.kind != scene::TraceEvent::Kind::Draw) continue;
        text.append(first ? "\n  " : ",\n  ").append(dumped(drawJson(in, paths, e)));
        first = false;
    }
    text.append(first ? "],\n" : "\n],\n");
    text.append(" \"max_depth\": ").append(std::to_string(in.trace.maxDepth));
    Json all = Json::object();
    for (std::size_t i = 0; i < in.scene.parameters.size(); ++i)
        all[in.scene.parameters[i].name] = in.pose.parameters.at(i);
    text.append(",\n \"parameters\": ").append(dumped(all));
    text.append(",\n \"time\": ").append(Json(in.pose.time).dump());
    return text + "}\n";
}

}  // namespace vkphong::capture
