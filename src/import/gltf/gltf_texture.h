// glTF textures as scene Textures (internal to the scene library): an image decoded once
// per (image, sampler) pair the materials use, the sampler's filters and wraps mapped to
// scene::Sampler.
#pragma once

#include "scene/texture.h"

#include <tiny_gltf.h>

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace vkphong::import {

// glTF's sampler (WebGL enums) in vkphong's terms. An undefined filter is linear with
// linear mipmaps, an undefined wrap is REPEAT, as the specification's defaults.
scene::Sampler samplerFromGltf(const tinygltf::Sampler* sampler);

class GltfTextures {
public:
    GltfTextures(const tinygltf::Model& model, std::string file, std::vector<scene::Texture>& out)
        : model_(model), file_(std::move(file)), out_(out) {}

    // The index in `out` of textures[index] (`where`: the JSON path naming it, for
    // messages), decoded on first use. Throws std::runtime_error "FILE: where: what".
    std::uint32_t texture(int index, const std::string& where);

private:
    const tinygltf::Model& model_;
    std::string file_;
    std::vector<scene::Texture>& out_;
    std::map<std::pair<int, int>, std::uint32_t> made_;  // (image, sampler) -> index in out_
};

}  // namespace vkphong::import
