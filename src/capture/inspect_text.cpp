// inspect --format text: the trace as the lecture writes the code, one call a line,
// indented by the pushes open, each node's path on its push and each draw's matrix below it.
#include "capture/inspect.h"

#include "inspect_names.h"

#include "scene/draw_names.h"

#include <cmath>
#include <cstdio>
#include <utility>

namespace vkphong::capture {
namespace {

std::string indent(std::size_t depth) { return std::string(2 * depth, ' '); }

std::string opLine(const scene::Scene& scene, const scene::TraceOp& op) {
    std::string line = opName(op.kind);
    line += '(';
    for (std::size_t i = 0; i < op.arguments.size(); ++i)
        line.append(i > 0 ? ", " : "").append(argumentText(scene, op.arguments[i]));
    return line + ")";
}

// Four rows, four decimals: enough to read off a rotation's cosines and a translation.
std::string matrixRows(const glm::mat4& m, std::size_t depth) {
    std::string rows;
    for (int row = 0; row < 4; ++row) {
        rows += indent(depth) + "  [";
        for (int column = 0; column < 4; ++column) {
            const float v = std::fabs(m[column][row]) < 5e-5f ? 0.0f : m[column][row];  // no "-0.0000"
            char cell[32];
            std::snprintf(cell, sizeof cell, " %9.4f", double(v));
            rows += cell;
        }
        rows += " ]\n";
    }
    return rows;
}

std::string drawLines(const Inspected& in, const std::vector<std::string>& paths, const scene::TraceEvent& e) {
    const scene::DrawNames names = scene::drawNames(in.scene, paths, e.draw);
    std::string line = indent(e.depth) + "draw mesh=" + names.mesh + " material=" + names.material;
    line.append("  // ").append(names.node).append(" geometry ").append(std::to_string(names.geometry));
    line.append(", depth ").append(std::to_string(e.depth)).append("\n");
    return line + matrixRows(e.draw.model, e.depth);
}

std::string header(const Inspected& in) {
    std::string text = "// vkphong inspect " + in.scene.file.string() + "\n";
    if (!in.scene.parameters.empty()) text += "// parameters: " + parameterList(in.scene, in.pose) + "\n";
    if (in.scene.animation) text += "// time: " + shortestFloat(in.pose.time) + " s\n";
    return text;
}

}  // namespace

std::string inspectText(const Inspected& in) {
    using Kind = scene::TraceEvent::Kind;
    const std::vector<std::string> paths = scene::nodePaths(in.scene.root);
    std::string text = header(in), entered;  // `entered`: the path the next push opens
    std::size_t draws = 0;
    for (const scene::TraceEvent& e : in.trace.events) {
        switch (e.kind) {
        case Kind::EnterNode: entered = "  // " + paths.at(e.node); break;
        case Kind::Push: text += indent(e.depth - 1) + "push" + std::exchange(entered, "") + "\n"; break;
        case Kind::Op: text += indent(e.depth) + opLine(in.scene, e.op) + "\n"; break;
        case Kind::Draw:
            text += drawLines(in, paths, e);
            ++draws;
            break;
        case Kind::Pop: text += indent(e.depth) + "pop\n"; break;
        case Kind::LeaveNode: break;
        }
    }
    return text + "// " + std::to_string(draws) + " draws, max depth " + std::to_string(in.trace.maxDepth) + "\n";
}

}  // namespace vkphong::capture
