#include "capture/scene_input.h"

#include "camera_placement.h"

#include "scene/animation.h"
#include "scene/model_animation.h"
#include "scenefile/loader.h"
#include "scenefile/model_scene.h"
#include "scenefile/transform_check.h"

#include "capture/errors.h"

#include <cmath>
#include <cstdio>
#include <optional>

namespace vkphong::capture {
namespace {

void printAll(const char* kind, const std::vector<std::string>& lines) {
    for (const std::string& line : lines) std::fprintf(stderr, "vkphong: %s: %s\n", kind, line.c_str());
}

// One of the request's assignments, "NAME=VALUE": a note when clamped; a refusal names
// the field it came from.
std::optional<std::string> assign(const scene::Scene& scene, scene::Pose& pose, const std::string& text) {
    try {
        const auto [name, value] = scenefile::parseAssignment(text);
        const auto clamped = scenefile::setParameter(scene, pose, name, value);
        return clamped ? std::optional(FieldText{Field::Assignments, " " + text + ": " + *clamped}.str()) : std::nullopt;
    } catch (const scenefile::AssignmentError& e) {
        throw UsageError({Field::Assignments, " " + std::string(e.what())});
    }
}

}  // namespace

scene::Scene loadSceneFile(const RenderOptions& options, scenefile::NodePaths* paths) {
    if (options.scene.empty()) return {};  // --frag alone: nothing to draw but the shader
    // A model file alone is a scene of its own (docs/cli.md, "Additions").
    scene::Scene scene = import::isModelFile(options.scene) ? scenefile::sceneForModel(options.scene, {}, paths)
                                                            : scenefile::loadScene(options.scene, {}, paths);
    if (options.animation) {
        try {
            scene::selectModelAnimation(scene, *options.animation);
        } catch (const std::out_of_range& e) {
            throw UsageError({Field::Animation, " " + std::to_string(*options.animation) + ": " + scene.file.string() + ": " + e.what()});
        }
    }
    return scene;
}

std::vector<std::string> applyOverrides(const RenderOptions& options, const scene::Scene& scene, float time,
                                        std::span<const std::pair<std::string, float>> values, scene::Pose& pose) {
    if (!std::isfinite(time)) throw UsageError({Field::Time, ": must be a finite number of seconds"});
    pose = scene::filePose(scene);
    scene::applyAnimation(scene, time, pose);  // --set then overrides a tracked parameter
    std::vector<std::string> notes;
    for (const std::string& text : options.assignments)
        if (auto note = assign(scene, pose, text)) notes.push_back(*note);
    for (const auto& [name, value] : values)
        if (auto clamped = scenefile::setParameter(scene, pose, name, value)) notes.push_back(name + ": " + *clamped);
    placeCamera(options, scene, pose);  // with the parameters' values after --set
    return notes;
}

void printNotes(const std::vector<std::string>& notes) { printAll("note", notes); }

// Notes and warnings are printed once the scene has loaded with every override, so a
// run that fails prints its one error alone; the viewer prints them again per reload,
// never per frame.
scene::PosedScene loadSceneWithOverrides(const RenderOptions& options) {
    scenefile::NodePaths paths;
    scene::PosedScene posed{loadSceneFile(options, &paths), {}};
    printNotes(applyOverrides(options, posed.scene, options.time, {}, posed.pose));
    printAll("warning", posed.scene.loadWarnings);
    printAll("warning", scenefile::singularTransformWarnings(posed.scene, paths, posed.pose.parameters));
    return posed;
}

}  // namespace vkphong::capture
