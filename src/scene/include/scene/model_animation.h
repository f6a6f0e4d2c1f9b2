// Which of a model's glTF animations the scene plays (docs/scene_format.md, "glTF
// animation"): a model file plays its first unless --animation N says otherwise; a
// scene file plays one an import names with "animation", or the first import's that
// --animation N picks.
#pragma once

#include "scene/scene.h"

#include <string>

namespace vkphong::scene {

// Scene::modelAnimations[index] becomes what scene.animation plays: its channels replace
// those of the model animation played before (Scene::modelAnimation), the scene file's
// own tracks stay. With tracks of its own the animation keeps its duration and loop (the
// scene file's clock); without, it takes the model animation's.
// Throws std::out_of_range with "the model has N animations (0 "Walk", ...)" or
// "the scene has no glTF animations" for an index it does not have.
void selectModelAnimation(Scene& scene, std::size_t index);

// "0 \"Walk\", 1 \"Run\"": the animations as --animation's message lists them.
std::string modelAnimationList(const Scene& scene);

}  // namespace vkphong::scene
