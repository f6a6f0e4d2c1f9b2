#include "viewer/tree_panel.h"

#include "viewer/tree_text.h"

#include "scene/traverse.h"

#include <imgui.h>

#include <string>

namespace vkphong::viewer {
namespace {

struct Walk {
    const scene::Scene& scene;
    std::span<const float> values;
    std::optional<TreeSelection>& selection;
    std::uint32_t next = 0;  // the preorder index of the node drawn next
    std::vector<std::size_t> path;
};

std::string nodeLabel(const scene::Node& node, std::size_t indexInParent, bool root) {
    std::string label = node.name.empty() ? std::string("#").append(std::to_string(root ? 0 : indexInParent)) : node.name;
    if (!node.geometry.empty()) label.append("  (").append(std::to_string(node.geometry.size())).append(" geometry)");
    return label;
}

void nodeRow(Walk& w, const scene::Node& node, std::size_t indexInParent) {
    const std::uint32_t index = w.next++;
    const bool selected = w.selection && w.selection->node == index;
    ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_DefaultOpen;
    if (selected) flags |= ImGuiTreeNodeFlags_Selected;
    ImGui::PushID(int(index));
    const bool open = ImGui::TreeNodeEx("node", flags, "%s", nodeLabel(node, indexInParent, index == 0).c_str());
    if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen())
        w.selection = selected ? std::nullopt : std::optional(TreeSelection{index, w.path});
    if (open) {
        for (const scene::TransformOp& op : node.transform)
            ImGui::TextDisabled("%s", opText(op, w.scene.parameters, w.values).c_str());
        for (std::size_t i = 0; i < node.children.size(); ++i) {
            w.path.push_back(i);
            nodeRow(w, node.children[i], i);
            w.path.pop_back();
        }
        ImGui::TreePop();
    } else {
        w.next += subtreeSize(node) - 1;  // the hidden nodes keep their numbers
    }
    ImGui::PopID();
}

void matrix(const char* title, const glm::mat4& m) {
    ImGui::TextUnformatted(title);
    for (const std::string& row : matrixRows(m)) ImGui::Text("  %s", row.c_str());
}

void selectedDetails(const scene::Scene& scene, std::span<const float> values, const TreeSelection& selection) {
    const scene::Node* node = nodeAt(scene.root, selection.path);
    if (!node) return;
    ImGui::Separator();
    scene::MatrixStack local;
    scene::apply(node->transform, values, local);
    matrix("local (the edge's operations):", local.top());
    matrix("world (root to here, on the right):", scene::nodeMatrix(scene.root, selection.path, values));
    const std::vector<std::string> params = pathParameters(scene.root, selection.path, scene.parameters, values);
    ImGui::Text("parameters on the path:%s", params.empty() ? " none" : "");
    for (const std::string& p : params) ImGui::Text("  %s", p.c_str());
}

}  // namespace

void treeSection(const scene::Scene& scene, std::span<const float> values, std::optional<TreeSelection>& selection) {
    Walk walk{scene, values, selection};
    nodeRow(walk, scene.root, 0);
    if (selection) selectedDetails(scene, values, *selection);
}

}  // namespace vkphong::viewer
