#include "scenefile/node_paths.h"

namespace vkphong::scenefile {
namespace {

// Names `nodes` (under `at`) depth first by `name`, which takes each node's place in
// the preorder.
template <typename Name>
void nameEach(const std::vector<scene::Node>& nodes, TreePath& at, std::size_t& next, NodePaths& paths, Name name) {
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        at.push_back(i);
        paths.set(at, name(next++));
        nameEach(nodes[i].children, at, next, paths, name);
        at.pop_back();
    }
}

}  // namespace

import::JsonPath NodePaths::of(const TreePath& node) const {
    if (const auto found = paths_.find(node); found != paths_.end()) return found->second;
    if (!fileNodes_) return {};
    // As the loader reads them: the root, then each level's "children" array.
    import::JsonPath path = import::JsonPath().key("root");
    for (const std::size_t i : node) path = path.key("children").index(i);
    return path;
}

void NodePaths::addImported(const TreePath& parent, const import::ImportedModel& model, const import::JsonPath& base, bool again) {
    TreePath at = parent;
    std::size_t next = 0;
    if (model.nodesByIndex || again) {
        nameEach(model.roots, at, next, *this, [&](std::size_t k) { return base.key("nodes").index(model.preorder.at(k)); });
    } else {
        nameEach(model.roots, at, next, *this, [&](std::size_t) { return base; });
    }
}

}  // namespace vkphong::scenefile
