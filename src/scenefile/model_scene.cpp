#include "scenefile/model_scene.h"

#include "scene/camera_fit.h"
#include "scene/model_animation.h"
#include "import/import.h"
#include "scene/traverse.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace vkphong::scenefile {
namespace {

// A directional light of the camera light kit, `elevation` degrees above the view axis
// and `azimuth` to its right, in eye space (x right, y up, the eye looking along -z).
scene::Light kitLight(float elevation, float azimuth, float intensity) {
    const float e = glm::radians(elevation), a = glm::radians(azimuth);
    scene::Light light{scene::Light::Type::Directional,
                       glm::vec3(std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a)), glm::vec3(intensity)};
    light.followsCamera = true;
    return light;
}

// The camera light kit (VTK's and f3d's placement, docs/scene_format.md "A model file
// alone"): a key light above and right of the eye, a fill from below left and a head
// light from the eye itself, all moving with the camera so every side seen is lit.
// A white face-on surface comes out 0.1 + 0.7 * 0.633 + 0.2 * 0.255 + 0.3 = 0.89, and no
// orientation exceeds 0.97 (La plus the length of the summed light vectors).
void addCameraLightKit(scene::Scene& scene) {
    scene.ambient = glm::vec3(0.1f);
    scene.lights.push_back(kitLight(50.0f, 10.0f, 0.7f));    // key
    scene.lights.push_back(kitLight(-75.0f, -10.0f, 0.2f));  // fill
    scene.lights.push_back(kitLight(0.0f, 0.0f, 0.3f));      // head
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

std::size_t geometryIn(const scene::Node& node) {
    std::size_t n = node.geometry.size();
    for (const scene::Node& child : node.children) n += geometryIn(child);
    return n;
}

// Why a model that loaded draws nothing, in the user's terms.
std::string whyNothingDrawn(const scene::Scene& scene) {
    if (scene.root.children.empty()) return "its scene holds no nodes";
    if (geometryIn(scene.root) == 0) return "none of its nodes holds a mesh";
    return "its meshes hold no faces with area, lines or points";
}

}  // namespace

scene::Scene sceneForModel(const std::filesystem::path& path, const scene::Limits& limits, NodePaths* paths) {
    scene::Scene scene;
    scene.file = path;
    scene.color = scene::ColorEncoding::Srgb;  // glTF's (and every model viewer's) encoding
    addModel(scene, path, limits, paths);
    // A model that brings its own lights (KHR_lights_punctual) is lit by them alone, as
    // its author lit it, with the same ambient so unlit sides are not black.
    const std::vector<float> values = scene.parameterValues();  // an animated model's rest pose
    if (scene::worldLights(scene, values).empty()) addCameraLightKit(scene);
    else scene.ambient = glm::vec3(0.2f);
    const std::optional<scene::BoundingSphere> bounds = scene::drawnBounds(scene, values);
    if (!bounds) throw import::SceneError(path.string() + ": the model draws nothing: " + whyNothingDrawn(scene));
    scene::Camera camera;
    camera.eye = scene::kDefaultFitDirection;
    camera.center = glm::vec3(0.0f);
    camera.fit = true;
    scene.camera = scene::fitCamera(camera, *bounds, 1.0f);
    return scene;
}

}  // namespace vkphong::scenefile
