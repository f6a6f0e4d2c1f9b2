#include "capture/scene_input.h"

#include "capture/camera_placement.h"

#include "scene/animation.h"
#include "scenefile/loader.h"
#include "scenefile/model_scene.h"
#include "scene/transform_check.h"

#include "capture/errors.h"

#include <cmath>
#include <cstdio>

namespace vkphong::capture {
namespace {

void printAll(const char* kind, const std::vector<std::string>& lines) {
    for (const std::string& line : lines) std::fprintf(stderr, "vkphong: %s: %s\n", kind, line.c_str());
}

}  // namespace

scene::Scene loadSceneFile(const RenderOptions& options) {
    // A model file alone is a scene of its own (docs/cli.md, "Additions").
    return scene::isModelFile(options.scene) ? scene::sceneForModel(options.scene) : scene::loadScene(options.scene);
}

std::vector<std::string> applyOverrides(const RenderOptions& options, scene::Scene& scene, float time,
                                        std::span<const std::pair<std::string, float>> values) {
    if (!std::isfinite(time)) throw UsageError("--time: must be a finite number of seconds");
    scene::applyAnimation(scene, time);  // --set then overrides a tracked parameter
    std::vector<std::string> notes;
    for (const std::string& text : options.assignments) {
        const auto [name, value] = scene::parseAssignment(text);
        if (auto clamped = scene::setParameter(scene, name, value)) notes.push_back("--set " + text + ": " + *clamped);
    }
    for (const auto& [name, value] : values)
        if (auto clamped = scene::setParameter(scene, name, value)) notes.push_back(name + ": " + *clamped);
    // With the parameters' values after --set.
    placeCamera(options, scene);
    return notes;
}

void printNotes(const std::vector<std::string>& notes) { printAll("note", notes); }

// Notes and warnings are printed once the scene has loaded with every override, so a
// run that fails prints its one error alone; the viewer prints them again per reload,
// never per frame.
scene::Scene loadSceneWithOverrides(const RenderOptions& options) {
    scene::Scene scene = loadSceneFile(options);
    printNotes(applyOverrides(options, scene, options.time, {}));
    printAll("warning", scene.loadWarnings);
    printAll("warning", scene::singularTransformWarnings(scene, scene.parameterValues()));
    return scene;
}

}  // namespace vkphong::capture
