#include "obj_import.h"

#include "gltf_material.h"

namespace vkphong::scene {

ImportedModel importObj(const std::filesystem::path& path, const JsonPath& base, const ImportBudget& budget) {
    ImportedModel model;
    const std::size_t room = budget.limits.sceneTriangles - std::min(budget.limits.sceneTriangles, budget.triangles);
    try {
        model.meshes.push_back(loadObj(path, std::min(budget.limits.meshTriangles, room)));
    } catch (const std::runtime_error& e) {  // io::InputFileError among them
        throw ImportError(e.what());
    }
    model.meshNames.push_back(path.filename().string());
    model.materials.push_back(defaultModelMaterial());
    Node node;
    node.name = path.stem().string();
    node.path = base;
    node.geometry.push_back(Geometry{0, 0, {}});
    model.roots.push_back(std::move(node));
    model.preorder.push_back(0);
    model.files.push_back(path);
    model.nodeCount = model.geometryCount = 1;
    model.triangleCount = model.meshes.front().indices.size() / 3;
    return model;
}

}  // namespace vkphong::scene
