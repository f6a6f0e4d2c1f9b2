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

    // The node's JSON path; the empty path for one no file names (a model's root).
    const import::JsonPath& of(const TreePath& node) const;

    // The nodes of `model`, placed under `parent` (the importing node, or the root of a
    // model given alone), as the import at `base` names them: base.nodes[N] by glTF
    // index, depth first; an OBJ's one node is `base` itself unless `again` (a second
    // import of the file), which names it base.nodes[0] as a glTF node.
    void addImported(const TreePath& parent, const import::ImportedModel& model, const import::JsonPath& base, bool again = false);

private:
    std::map<TreePath, import::JsonPath> paths_;
};

}  // namespace vkphong::scenefile
