// Edits to a loaded scene's lighting and materials, kept within what the loader accepts
// from a file: colours in [0, 1], intensities finite and >= 0 (above 1 too), a light's
// directions unit vectors (a zero one is not taken), a spot's cutoff in [0, 90] or 180,
// its exponent in [0, 128], attenuation >= 0 and not all zero (all zero is not taken),
// shininess >= 0. The viewer's panel goes through these as its sliders go through
// Controls::setParameter. Each set* returns whether the scene changed.
#pragma once

#include "scene/scene.h"

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace vkphong::viewer {

bool setAmbient(scene::Scene& scene, glm::vec3 la);
bool setMaterial(scene::Scene& scene, std::size_t index, const scene::Material& material);

// `edited` made acceptable, field by field, keeping `current`'s value for a field that
// cannot be (a zero direction, all-zero attenuation, a number that is not finite) and
// `current`'s type: an edit changes a light, not what kind of light it is.
scene::Light checkedLight(const scene::Light& current, const scene::Light& edited);

// Scene::lights[index] (world space).
bool setLight(scene::Scene& scene, std::size_t index, const scene::Light& light);

// A light held by a node: lights[index] of the node reached from the root by
// `childPath` (child indices), in that node's frame.
struct NodeLightRef {
    std::vector<std::size_t> childPath;
    std::size_t index = 0;
    std::string nodeName;  // the holder's name, empty when it has none
};

// Every node light in traversal order: the order traverse() places them in, so the
// k-th is worldLights()[scene.lights.size() + k].
std::vector<NodeLightRef> nodeLights(const scene::Scene& scene);

// The node light `ref` names; null when the tree no longer has it (after a reload).
const scene::Light* findNodeLight(const scene::Scene& scene, const NodeLightRef& ref);

bool setNodeLight(scene::Scene& scene, const NodeLightRef& ref, const scene::Light& light);

}  // namespace vkphong::viewer
