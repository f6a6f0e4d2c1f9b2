// Where the scene file holds each node ("root.children[1]", "root.children[0].import.nodes[3]"),
// for messages: kept by the reader beside the Scene, not in its nodes, keyed by the
// node's child indices from the root (the Node tree's own path).
#pragma once

#include "import/imported_model.h"
#include "import/json_path.h"

#include <cstddef>
#include <map>
#include <vector>

namespace vkphong::scenefile {

using TreePath = std::vector<std::size_t>;  // child indices from the root: {} is the root

class NodePaths {
public:
    void set(const TreePath& node, import::JsonPath path) { paths_[node] = std::move(path); }
    // The tree is a scene file's: a node not set names its place, root.children[1] for
    // {1} (kept as a rule, not a path per node: a file may hold 100,000).
    void nameFileNodes() { fileNodes_ = true; }

    // The node's JSON path (of a node in the tree); the empty path for one no file names
    // (a model's root).
    import::JsonPath of(const TreePath& node) const;

    // The nodes of `model`, placed under `parent` (the importing node, or the root of a
    // model given alone), as the import at `base` names them: base.nodes[N] by glTF
    // index, depth first; an OBJ's one node is `base` itself unless `again` (a second
    // import of the file), which names it base.nodes[0] as a glTF node.
    void addImported(const TreePath& parent, const import::ImportedModel& model, const import::JsonPath& base, bool again = false);

private:
    std::map<TreePath, import::JsonPath> paths_;
    bool fileNodes_ = false;
};

}  // namespace vkphong::scenefile
