// The names the instruments give what a draw came from (docs/cli.md, "inspect"): its
// node's path from the root, its geometry's index in the node, its mesh and material.
// inspect, the ID legend, probe and the viewer's panel all name draws this way.
#pragma once

#include "scene/scene.h"
#include "scene/traverse.h"

#include <cstdint>
#include <string>
#include <vector>

namespace vkphong::scene {

// Each node's path, by its index in the tree's preorder (Draw::node; the root 0): the
// names from the root down joined by "/", a node without a name written "#I", I its
// index among its parent's children (the root "#0").
std::vector<std::string> nodePaths(const Node& root);

struct DrawNames {
    std::string node;  // nodePaths()[draw.node]
    std::uint32_t geometry = 0;
    std::string mesh;      // Scene::meshNames
    std::string material;  // Material::name, or "#I" where it has none
};

DrawNames drawNames(const Scene& scene, const std::vector<std::string>& paths, const Draw& draw);

}  // namespace vkphong::scene
