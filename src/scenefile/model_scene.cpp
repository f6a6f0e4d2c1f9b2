#include "scenefile/model_scene.h"

#include "scene/camera_fit.h"
#include "scene/model_animation.h"
#include "import/import.h"
#include "scene/traverse.h"

#include <algorithm>

namespace vkphong::scenefile {
namespace {

// A key light from above, right and in front (the default camera's side), a dimmer fill
// from the left, and ambient light so that faces turned from both are not black.
void addDefaultLights(scene::Scene& scene) {
    scene.ambient = glm::vec3(0.2f);
    scene.lights.push_back({scene::Light::Type::Directional, glm::normalize(glm::vec3(1.0f, 2.0f, 1.5f)), glm::vec3(0.8f)});
    scene.lights.push_back({scene::Light::Type::Directional, glm::normalize(glm::vec3(-1.5f, 0.5f, 0.5f)), glm::vec3(0.3f)});
}

// The model under the root: its nodes, meshes, materials and textures as imported.
void addModel(scene::Scene& scene, const std::filesystem::path& path, const scene::Limits& limits, NodePaths* paths) {
    import::ImportedModel model;
    const scene::ImportBudget budget{limits, 1, 0, 0, 1};
    try {
        model = import::importModel(path, budget);
    } catch (const import::ImportError& e) {
        throw import::SceneError(e.what());
    }
    if (paths) paths->addImported({}, model, {});  // "nodes[N]" as in the model's own messages
    scene.meshes = std::move(model.meshes);
    for (const std::string& name : model.meshNames) scene.meshNames.push_back(path.string() + ": " + name);
    scene.materials = std::move(model.materials);
    scene.textures = std::move(model.textures);
    scene.root.children = std::move(model.roots);
    scene.modelCameras = std::move(model.cameras);  // their paths from the roots: from the root
    scene.inputFiles = std::move(model.files);
    scene.parameters = std::move(model.parameters);
    scene.modelAnimations = std::move(model.animations);
    if (!scene.modelAnimations.empty()) scene::selectModelAnimation(scene, 0);  // the first plays
    scene.loadWarnings = std::move(model.warnings);
}

}  // namespace

scene::Scene sceneForModel(const std::filesystem::path& path, const scene::Limits& limits, NodePaths* paths) {
    scene::Scene scene;
    scene.file = path;
    addModel(scene, path, limits, paths);
    // A model that brings its own lights (KHR_lights_punctual) is lit by them alone, as
    // its author lit it, with the same ambient so unlit sides are not black.
    const std::vector<float> values = scene.parameterValues();  // an animated model's rest pose
    if (scene::worldLights(scene, values).empty()) addDefaultLights(scene);
    else scene.ambient = glm::vec3(0.2f);
    const std::optional<scene::BoundingSphere> bounds = scene::drawnBounds(scene, values);
    if (!bounds) throw import::SceneError(path.string() + ": the model draws no triangles");
    scene::Camera camera;
    camera.eye = scene::kDefaultFitDirection;
    camera.center = glm::vec3(0.0f);
    camera.fit = true;
    scene.camera = scene::fitCamera(camera, *bounds, 1.0f);
    return scene;
}

}  // namespace vkphong::scenefile
