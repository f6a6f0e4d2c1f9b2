// glTF node animation (internal to the import library; docs/scene_format.md, "glTF
// animation"): the translation, rotation and scale an animation channel targets become
// parameters the node's transform reads, and each glTF animation a scene::Animation whose
// channels drive them, so --time, --frames and the viewer's clock play it through the
// same Pose as a scene file's tracks.
#pragma once

#include "gltf/gltf_accessor.h"

#include "scene/scene.h"

#include <tiny_gltf.h>

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace vkphong::import {

class GltfAnimations {
public:
    // Finds the nodes some channel animates. Channels on morph weights and on targets
    // other than a node's TRS are counted for warnings(), not read.
    GltfAnimations(const tinygltf::Model& model, const AccessorReader& reader, std::string file);

    bool animates(std::size_t node) const { return animated_.count(node) > 0; }

    // Node `index`'s edge as translate, quaternion, scale (T * R * S), the animated
    // properties as parameters appended to `parameters` at the node's own values, the
    // others as numbers. Throws for a node with a matrix (glTF forbids animating one).
    scene::Transform edge(const tinygltf::Node& n, std::size_t index, std::vector<scene::Parameter>& parameters);

    // The file's animations in file order, each channel on the parameters edge() made
    // (a channel on a node outside the drawn scene is left out). Loops, as viewers play them.
    std::vector<scene::Animation> read() const;

    // "N animation channels ..." for what read() leaves out.
    std::vector<std::string> warnings() const;

private:
    enum Path { kTranslation, kRotation, kScale, kPaths };
    scene::Channel channel(const tinygltf::Animation& a, const tinygltf::AnimationChannel& c, const std::string& where) const;
    std::vector<float> times(int accessor, const std::string& where) const;

    const tinygltf::Model& model_;
    const AccessorReader& reader_;
    std::string file_;
    std::map<std::size_t, std::array<bool, kPaths>> animated_;              // node: which paths
    std::map<std::pair<std::size_t, int>, std::uint32_t> firstParameter_;  // (node, path)
    std::size_t weightChannels_ = 0, otherChannels_ = 0;
};

}  // namespace vkphong::import
