// A scene node's "import" of a glTF model with its "joints" and "materials" (internal to
// the loader): the model's nodes become the node's children, its meshes and materials
// join the scene's, its files join Scene::inputFiles and its warnings Scene::loadWarnings.
#pragma once

#include "import/imported_model.h"
#include "json_reader.h"
#include "scenefile/node_paths.h"

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <vector>

namespace vkphong::scenefile {

// What the loader has read so far, against Limits.
struct LoadCounts {
    std::size_t nodes = 0, geometry = 0, triangles = 0, lights = 0;
};

class ModelImports {
public:
    using TransformReader = std::function<scene::Transform(const Reader&)>;

    ModelImports(scene::Scene& scene, NodePaths& paths, std::filesystem::path folder, const scene::Limits& limits,
                 TransformReader readTransform)
        : scene_(scene), paths_(paths), folder_(std::move(folder)), limits_(limits), readTransform_(std::move(readTransform)) {}

    // The node `r` (at depth `depth`, reached by `treePath` from the root) imports a
    // model: its children, joints and material overrides go into `node`; `counts` grow
    // by what the model adds, and the paths the model's nodes. The scene's first import
    // gives Scene::modelCameras.
    void read(const Reader& r, scene::Node& node, int depth, const std::vector<std::size_t>& treePath, LoadCounts& counts);

private:
    struct Loaded {
        import::ImportedModel model;
        std::uint32_t meshBase = 0;     // where its meshes start in Scene::meshes
        std::uint32_t textureBase = 0;  // and its textures in Scene::textures
    };
    Loaded& load(const Reader& path, int depth, const LoadCounts& counts);
    void applyJoints(const Reader& joints, std::vector<scene::Node>& roots) const;
    std::vector<std::optional<std::uint32_t>> overrides(const Reader& materials, std::vector<scene::Material>& imported) const;
    void addAnimations(const Reader& r, const import::ImportedModel& model, std::vector<scene::Node>& roots);
    void merge(const Reader& import, const Loaded& loaded, std::vector<scene::Material> materials,
               const std::vector<std::optional<std::uint32_t>>& mapped, std::vector<scene::Node>& roots);

    scene::Scene& scene_;
    NodePaths& paths_;
    std::filesystem::path folder_;
    scene::Limits limits_;
    TransformReader readTransform_;
    std::map<std::string, Loaded> loaded_;  // by the path as opened: a file imported twice is read once
    std::optional<std::size_t> sceneMaterials_;  // the scene file's own, before any import's
    std::map<std::string, int> importsOf_;       // how often each file was imported so far
    bool firstImport_ = true;
};

}  // namespace vkphong::scenefile
