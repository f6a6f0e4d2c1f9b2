#include "scene_input.h"

#include "camera_options.h"

#include "scene/animation.h"
#include "scene/loader.h"
#include "scene/model_scene.h"
#include "scene/transform_check.h"

#include "errors.h"

#include <cmath>
#include <cstdio>

namespace vkphong::app {
namespace {

void printAll(const char* kind, const std::vector<std::string>& lines) {
    for (const std::string& line : lines) std::fprintf(stderr, "vkphong: %s: %s\n", kind, line.c_str());
}

}  // namespace

// Notes and warnings are printed once the scene has loaded with every override, so a
// run that fails prints its one error alone; the viewer prints them again per reload,
// never per frame.
scene::Scene loadSceneWithOverrides(const RenderOptions& options) {
    // A model file alone is a scene of its own (CLI.md, "Additions").
    scene::Scene scene =
        scene::isModelFile(options.scene) ? scene::sceneForModel(options.scene) : scene::loadScene(options.scene);
    if (!std::isfinite(options.time)) throw UsageError("--time: must be a finite number of seconds");
    scene::applyAnimation(scene, options.time);  // --set then overrides a tracked parameter
    std::vector<std::string> notes;
    for (const std::string& text : options.assignments) {
        const auto [name, value] = scene::parseAssignment(text);
        if (auto clamped = scene::setParameter(scene, name, value)) notes.push_back("--set " + text + ": " + *clamped);
    }
    // With the parameters' values after --set.
    placeCamera(options, scene);
    printAll("note", notes);
    printAll("warning", scene.loadWarnings);
    printAll("warning", scene::singularTransformWarnings(scene, scene.parameterValues()));
    return scene;
}

}  // namespace vkphong::app
