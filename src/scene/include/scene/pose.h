// The per-frame state a loaded Scene is drawn at: parameter values, the animation clock
// and the camera. Capture, batch and viewer each hold one, so the Scene stays as the
// file says (Parameter::value and Scene::camera are where a Pose starts).
#pragma once

#include "scene/scene.h"

#include <vector>

namespace vkphong::scene {

struct Pose {
    std::vector<float> parameters;  // Scene::parameters order
    float time = 0.0f;              // seconds on the animation clock
    Camera camera;
};

// A scene as loaded and the pose a command draws it at (its overrides applied).
struct PosedScene {
    Scene scene;
    Pose pose;
};

// The file's pose: each parameter at its value, time 0, the scene's camera.
Pose filePose(const Scene& scene);

// The animation at `t` seconds: every tracked parameter at its track's value, clamped
// to its min/max; the others keep the pose's. pose.time becomes `t`. A scene without
// animation changes only pose.time.
void applyAnimation(const Scene& scene, float t, Pose& pose);

// The scene's parameters (names, ranges) with the pose's values: what metadata records.
std::vector<Parameter> posedParameters(const Scene& scene, const Pose& pose);

}  // namespace vkphong::scene
