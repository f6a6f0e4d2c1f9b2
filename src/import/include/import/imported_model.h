// What an importer (glTF, OBJ) gives the loader: nodes, meshes, materials, textures,
// cameras, and what it read, as plain data the loader and sceneForModel merge.
#pragma once

#include "scene/limits.h"
#include "scene/scene.h"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace vkphong::import {

struct ImportedModel {
    std::vector<scene::Node> roots;  // geometry indexes the meshes and materials below
    std::vector<scene::Mesh> meshes;
    std::vector<std::string> meshNames;  // "meshes[0].primitives[1]"
    // The file's materials in file order (named as in the file, or "materials[N]"), then
    // defaultModelMaterial() if a primitive names none.
    std::vector<scene::Material> materials;
    std::vector<scene::Texture> textures;  // what the materials' `texture` indexes
    // By glTF index; none if no node uses it. nodePath from the roots: roots[nodePath[0]]...
    std::vector<std::optional<scene::ImportedCamera>> cameras;
    // The animated nodes' translation, rotation and scale components, which their
    // transforms read, and the file's animations driving them (gltf/gltf_animation.h).
    std::vector<scene::Parameter> parameters;
    std::vector<scene::Animation> animations;
    std::vector<std::size_t> preorder;  // the glTF index of each node of `roots`, depth first
    // Whether a scene file names the nodes by index (glTF: "nodes[N]"); an OBJ's one node
    // is named by the import itself (scenefile/node_paths.h).
    bool nodesByIndex = true;
    std::vector<std::filesystem::path> files;            // the file, then its buffers and images
    std::vector<std::string> warnings;                   // "FILE: what"
    std::size_t nodeCount = 0, geometryCount = 0, triangleCount = 0;
    std::size_t lightCount = 0;  // KHR_lights_punctual lights placed in `roots`' nodes
};

class ImportError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace vkphong::import
