#include "scene/draw_names.h"

namespace vkphong::scene {
namespace {

// "#I" (GCC 12 warns falsely of an overlap in "#" + std::to_string).
std::string numbered(std::size_t index) { return std::string("#").append(std::to_string(index)); }

std::string component(const Node& node, std::size_t childIndex) {
    return node.name.empty() ? numbered(childIndex) : node.name;
}

void addPaths(const Node& node, const std::string& path, std::vector<std::string>& paths) {
    paths.push_back(path);
    for (std::size_t i = 0; i < node.children.size(); ++i)
        addPaths(node.children[i], path + "/" + component(node.children[i], i), paths);
}

}  // namespace

std::vector<std::string> nodePaths(const Node& root) {
    std::vector<std::string> paths;
    addPaths(root, component(root, 0), paths);
    return paths;
}

DrawNames drawNames(const Scene& scene, const std::vector<std::string>& paths, const Draw& draw) {
    DrawNames names;
    names.node = paths.at(draw.node);
    names.geometry = draw.geometry;
    names.mesh = draw.mesh < scene.meshNames.size() ? scene.meshNames[draw.mesh] : numbered(draw.mesh);
    const std::string& material = scene.materials.at(draw.material).name;
    names.material = material.empty() ? numbered(draw.material) : material;
    return names;
}

}  // namespace vkphong::scene
