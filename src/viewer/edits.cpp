#include "viewer/edits.h"

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

namespace vkphong::viewer {
namespace {

glm::vec3 unitColour(glm::vec3 c) { return glm::clamp(c, glm::vec3(0.0f), glm::vec3(1.0f)); }

// Intensities are finite and non-negative, and may exceed 1 (docs/scene_format.md).
glm::vec3 intensity(glm::vec3 c) {
    for (int i = 0; i < 3; ++i) c[i] = std::isfinite(c[i]) ? std::max(c[i], 0.0f) : 0.0f;
    return c;
}

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The unit vector along `d`, or `keep` when `d` has no direction (zero, not finite).
glm::vec3 unitOr(glm::vec3 d, glm::vec3 keep) {
    const float length = glm::length(d);
    return finite(d) && length > 1e-4f && std::isfinite(length) ? d / length : keep;
}

// GL's spot cutoff: [0, 90], or exactly 180 for no cone. Anything above 90 but 180 is
// taken as 90, the widest cone, since a slider dragged past its end means "widest".
float cutoff(float edited, float keep) {
    if (!std::isfinite(edited)) return keep;
    if (edited == scene::kNoCone) return edited;
    return std::clamp(edited, 0.0f, 90.0f);
}

glm::vec3 attenuation(glm::vec3 edited, glm::vec3 keep) {
    glm::vec3 k = keep;
    for (int i = 0; i < 3; ++i) {
        if (std::isfinite(edited[i])) k[i] = std::max(edited[i], 0.0f);
    }
    return k == glm::vec3(0.0f) ? keep : k;  // att = 1 / 0 everywhere: not a light
}

bool sameLight(const scene::Light& a, const scene::Light& b) {
    return a.type == b.type && a.toLight == b.toLight && a.intensity == b.intensity && a.position == b.position &&
           a.direction == b.direction && a.cutoff == b.cutoff && a.exponent == b.exponent &&
           a.attenuation == b.attenuation;
}

bool replace(scene::Light& light, const scene::Light& edited) {
    const scene::Light checked = checkedLight(light, edited);
    if (sameLight(light, checked)) return false;
    light = checked;
    return true;
}

template <typename T>
bool assign(T& to, const T& value) {
    if (to == value) return false;
    to = value;
    return true;
}

void collect(const scene::Node& node, std::vector<std::size_t>& path, std::vector<NodeLightRef>& out) {
    for (std::size_t i = 0; i < node.lights.size(); ++i) out.push_back({path, i, node.name});
    for (std::size_t c = 0; c < node.children.size(); ++c) {
        path.push_back(c);
        collect(node.children[c], path, out);
        path.pop_back();
    }
}

// Node or const Node: the same walk for finding and for editing.
template <typename N>
N* nodeAt(N& root, const std::vector<std::size_t>& childPath) {
    N* node = &root;
    for (const std::size_t c : childPath) {
        if (c >= node->children.size()) return nullptr;
        node = &node->children[c];
    }
    return node;
}

}  // namespace

bool setAmbient(scene::Scene& scene, glm::vec3 la) { return assign(scene.ambient, intensity(la)); }

scene::Light checkedLight(const scene::Light& current, const scene::Light& edited) {
    scene::Light out = current;
    out.toLight = unitOr(edited.toLight, current.toLight);
    out.intensity = intensity(edited.intensity);
    if (finite(edited.position)) out.position = edited.position;
    out.direction = unitOr(edited.direction, current.direction);
    out.cutoff = cutoff(edited.cutoff, current.cutoff);
    out.exponent = std::isfinite(edited.exponent) ? std::clamp(edited.exponent, 0.0f, 128.0f) : current.exponent;
    out.attenuation = attenuation(edited.attenuation, current.attenuation);
    return out;
}

bool setLight(scene::Scene& scene, std::size_t index, const scene::Light& light) {
    return index < scene.lights.size() && replace(scene.lights[index], light);
}

std::vector<NodeLightRef> nodeLights(const scene::Scene& scene) {
    std::vector<NodeLightRef> out;
    std::vector<std::size_t> path;
    collect(scene.root, path, out);
    return out;
}

const scene::Light* findNodeLight(const scene::Scene& scene, const NodeLightRef& ref) {
    const scene::Node* node = nodeAt(scene.root, ref.childPath);
    return node && ref.index < node->lights.size() ? &node->lights[ref.index] : nullptr;
}

bool setNodeLight(scene::Scene& scene, const NodeLightRef& ref, const scene::Light& light) {
    scene::Node* node = nodeAt(scene.root, ref.childPath);
    return node && ref.index < node->lights.size() && replace(node->lights[ref.index], light);
}

bool setMaterial(scene::Scene& scene, std::size_t index, const scene::Material& material) {
    if (index >= scene.materials.size()) return false;
    scene::Material& m = scene.materials[index];
    bool changed = assign(m.ke, unitColour(material.ke));
    changed |= assign(m.ka, unitColour(material.ka));
    changed |= assign(m.kd, unitColour(material.kd));
    changed |= assign(m.ks, unitColour(material.ks));
    changed |= assign(m.shininess, std::max(material.shininess, 0.0f));
    return changed;
}

}  // namespace vkphong::viewer
