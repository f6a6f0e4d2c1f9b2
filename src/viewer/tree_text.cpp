#include "viewer/tree_text.h"

#include <algorithm>
#include <cstdio>

namespace vkphong::viewer {
namespace {

std::string number(float v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", double(v));
    return text;
}

std::string valueText(const scene::Value& v, std::span<const scene::Parameter> parameters, std::span<const float> values) {
    const std::string resolved = number(scene::resolve(v, values));
    if (!v.parameter || *v.parameter >= parameters.size()) return resolved;
    return (v.negate ? "-" : "") + parameters[*v.parameter].name + "=" + resolved;
}

std::string vectorText(std::span<const scene::Value> vs, std::span<const scene::Parameter> parameters,
                       std::span<const float> values) {
    std::string text;
    for (const scene::Value& v : vs) text.append(text.empty() ? "" : " ").append(valueText(v, parameters, values));
    return text;
}

void addParameters(const scene::Transform& t, std::vector<std::uint32_t>& used) {
    const auto add = [&](const scene::Value& v) {
        if (v.parameter && std::find(used.begin(), used.end(), *v.parameter) == used.end()) used.push_back(*v.parameter);
    };
    for (const scene::TransformOp& op : t) {
        for (const scene::Value& v : op.vector) add(v);
        add(op.angle);
        for (const scene::Value& v : op.matrix) add(v);
    }
}

}  // namespace

std::string opText(const scene::TransformOp& op, std::span<const scene::Parameter> parameters,
                   std::span<const float> values) {
    using Kind = scene::TransformOp::Kind;
    switch (op.kind) {
    case Kind::Translate: return "translate " + vectorText(op.vector, parameters, values);
    case Kind::Scale: return "scale " + vectorText(op.vector, parameters, values);
    case Kind::Rotate:
        return "rotate " + valueText(op.angle, parameters, values) + " about " + vectorText(op.vector, parameters, values);
    case Kind::Quaternion:
        return "quaternion " + vectorText(op.vector, parameters, values) + " " + valueText(op.angle, parameters, values);
    case Kind::Matrix: return "matrix " + vectorText(op.matrix, parameters, values);
    }
    return "?";
}

const scene::Node* nodeAt(const scene::Node& root, std::span<const std::size_t> childPath) {
    const scene::Node* node = &root;
    for (const std::size_t i : childPath) {
        if (i >= node->children.size()) return nullptr;
        node = &node->children[i];
    }
    return node;
}

std::optional<std::vector<std::size_t>> childPathOf(const scene::Node& root, std::uint32_t index) {
    std::vector<std::size_t> path;
    const scene::Node* node = &root;
    std::uint32_t at = 0;  // node's preorder index
    while (at != index) {
        std::uint32_t next = at + 1;  // the first child's
        std::size_t child = 0;
        while (child < node->children.size() && index >= next + subtreeSize(node->children[child]))
            next += subtreeSize(node->children[child++]);
        if (child == node->children.size()) return std::nullopt;
        path.push_back(child);
        node = &node->children[child];
        at = next;
    }
    return path;
}

std::uint32_t subtreeSize(const scene::Node& node) {
    std::uint32_t n = 1;
    for (const scene::Node& child : node.children) n += subtreeSize(child);
    return n;
}

std::vector<std::string> pathParameters(const scene::Node& root, std::span<const std::size_t> childPath,
                                        std::span<const scene::Parameter> parameters, std::span<const float> values) {
    std::vector<std::uint32_t> used;
    const scene::Node* node = &root;
    addParameters(node->transform, used);
    for (const std::size_t i : childPath) {
        if (i >= node->children.size()) break;
        node = &node->children[i];
        addParameters(node->transform, used);
    }
    std::vector<std::string> out;
    for (const std::uint32_t p : used)
        if (p < parameters.size() && p < values.size()) out.push_back(parameters[p].name + " = " + number(values[p]));
    return out;
}

std::pair<std::size_t, std::size_t> drawRange(const scene::DrawList& draws, std::uint32_t first, std::uint32_t count) {
    std::size_t begin = draws.size(), end = 0;
    for (std::size_t i = 0; i < draws.size(); ++i)
        if (draws[i].node >= first && draws[i].node - first < count) {
            begin = std::min(begin, i);
            end = i + 1;
        }
    return begin < end ? std::pair{begin, end} : std::pair<std::size_t, std::size_t>{0, 0};
}

std::vector<std::string> matrixRows(const glm::mat4& m) {
    std::vector<std::string> rows;
    for (int r = 0; r < 4; ++r) {
        char text[96];
        std::snprintf(text, sizeof text, "%9.4g %9.4g %9.4g %9.4g", double(m[0][r]), double(m[1][r]), double(m[2][r]),
                      double(m[3][r]));
        rows.push_back(text);
    }
    return rows;
}

}  // namespace vkphong::viewer
