// glTF textures as scene Textures (internal to the scene library): an image decoded once
// per (image, sampler, colour or data) the materials use, the sampler's filters and
// wraps mapped to scene::Sampler.
#pragma once

#include "scene/texture.h"

#include <tiny_gltf.h>

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace vkphong::import {

// glTF's sampler (WebGL enums) in vkphong's terms. An undefined filter is linear with
// linear mipmaps, an undefined wrap is REPEAT, as the specification's defaults.
scene::Sampler samplerFromGltf(const tinygltf::Sampler* sampler);

// What a warning about an image says follows: the material is drawn as if the map were
// absent (issue 20: a missing texture does not refuse the model).
inline constexpr const char* kLeftOff = "the map is left off (drawn as without it)";

class GltfTextures {
public:
    GltfTextures(const tinygltf::Model& model, std::string file, std::vector<scene::Texture>& out,
                 std::vector<std::string>& warnings)
        : model_(model), file_(std::move(file)), out_(out), warnings_(warnings) {}

    // The index in `out` of textures[index] (`where`: the JSON path naming it, for
    // messages) decoded on first use, as colour data (srgb: base colour, emissive) or
    // not (normal, occlusion, metallic-roughness): an image used both ways becomes two
    // textures. None when its image could not be read or decoded: one warning per image
    // "FILE: where: NAME: what: the map is left off ...". Throws std::runtime_error for
    // an index out of range.
    std::optional<std::uint32_t> texture(int index, const std::string& where, bool srgb);

private:
    std::optional<scene::Texture> decode(int source, const std::string& where);

    const tinygltf::Model& model_;
    std::string file_;
    std::vector<scene::Texture>& out_;
    std::vector<std::string>& warnings_;
    std::map<std::tuple<int, int, bool>, std::uint32_t> made_;  // (image, sampler, srgb) -> index in out_
    std::set<int> unusable_;  // images warned about (and -1 - t for a texture t without one)
};

}  // namespace vkphong::import
