#include "capture/inspect.h"

#include "inspect_names.h"

#include "capture/scene_input.h"

#include <charconv>
#include <cstdio>

namespace vkphong::capture {

std::string shortestFloat(float x) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, x == 0.0f ? 0.0f : x).ptr;  // no "-0"
    return std::string(text, end);
}

const char* opName(scene::TransformOp::Kind kind) {
    switch (kind) {
    case scene::TransformOp::Kind::Translate: return "translate";
    case scene::TransformOp::Kind::Rotate: return "rotate";
    case scene::TransformOp::Kind::Scale: return "scale";
    case scene::TransformOp::Kind::Matrix: return "matrix";
    case scene::TransformOp::Kind::Quaternion: break;
    }
    return "quaternion";
}

std::string argumentText(const scene::Scene& scene, const scene::TraceArgument& a) {
    if (!a.parameter) return shortestFloat(a.value);
    std::string text = a.negate ? "-" : "";
    return text.append(scene.parameters.at(*a.parameter).name).append("=").append(shortestFloat(a.value));
}

std::string parameterList(const scene::Scene& scene, const scene::Pose& pose) {
    std::string text;
    for (std::size_t i = 0; i < scene.parameters.size(); ++i) {
        if (i > 0) text += ' ';
        text.append(scene.parameters[i].name).append("=").append(shortestFloat(pose.parameters.at(i)));
    }
    return text;
}

int runInspect(const InspectOptions& options) {
    const scene::PosedScene posed = loadSceneWithOverrides(options.render);
    const scene::Trace trace = scene::traceTraversal(posed.scene, posed.pose.parameters);
    const Inspected in{posed.scene, posed.pose, trace};
    std::string text;
    switch (options.format) {
    case InspectFormat::Text: text = inspectText(in); break;
    case InspectFormat::Json: text = inspectJson(in); break;
    case InspectFormat::Gl: text = inspectGl(in); break;
    }
    // Made whole before a byte is written: a failure prints nothing half-done.
    if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0)
        throw std::runtime_error("stdout: could not write the inspection");
    return 0;
}

}  // namespace vkphong::capture
