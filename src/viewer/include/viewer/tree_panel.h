// The scene-tree section of the panel (docs/instruments.md, "Scene tree"): the nodes as
// a tree, each with its edge operations; selecting one shows its local (edge) and world
// matrices and the parameters on its path, and the viewer tints its subtree's draws.
#pragma once

#include "scene/scene.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace vkphong::viewer {

struct TreeSelection {
    std::uint32_t node = 0;            // preorder index, the root 0
    std::vector<std::size_t> path;     // child indices from the root
};

// Between ImGui::Begin and End. `selection` changes when a node is clicked (again: none).
void treeSection(const scene::Scene& scene, std::span<const float> values, std::optional<TreeSelection>& selection);

}  // namespace vkphong::viewer
