// The scene tree as the viewer's tree panel shows it (docs/instruments.md, "Scene
// tree"): each edge operation as text with its values resolved, the parameters a node's
// matrix depends on, and which draws a node's subtree made. Plain scene logic, no ImGui.
#pragma once

#include "scene/scene.h"
#include "scene/traverse.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace vkphong::viewer {

// "translate 0 h1=2 0", "rotate theta=30 about 0 1 0", "scale 2 2 2",
// "quaternion 0 0 0 1", "matrix 1 0 0 0 ..." (column-major): a parameter's value
// written NAME=VALUE (-NAME=VALUE when negated: the value is what is applied).
std::string opText(const scene::TransformOp& op, std::span<const scene::Parameter> parameters,
                   std::span<const float> values);

// The node reached by `childPath` (child indices from the root), or null.
const scene::Node* nodeAt(const scene::Node& root, std::span<const std::size_t> childPath);

// The child indices from the root to the node of preorder index `index` (the root 0:
// an empty path); none past the last node.
std::optional<std::vector<std::size_t>> childPathOf(const scene::Node& root, std::uint32_t index);

// Nodes in the subtree of `node`, itself included (preorder indices run over it).
std::uint32_t subtreeSize(const scene::Node& node);

// The parameters the edges from the root to the node at `childPath` read, in order of
// first use: "NAME = VALUE".
std::vector<std::string> pathParameters(const scene::Node& root, std::span<const std::size_t> childPath,
                                        std::span<const scene::Parameter> parameters, std::span<const float> values);

// The draws whose node is in preorder [first, first + count): [begin, end) indices of
// `draws` (the subtree's draws are consecutive: the traversal is preorder); empty when none.
std::pair<std::size_t, std::size_t> drawRange(const scene::DrawList& draws, std::uint32_t first, std::uint32_t count);

// A matrix as four rows of four numbers (%.4g), for the panel.
std::vector<std::string> matrixRows(const glm::mat4& m);

}  // namespace vkphong::viewer
