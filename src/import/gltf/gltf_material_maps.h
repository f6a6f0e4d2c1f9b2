// A glTF material's textures and alpha as scene data (internal to the scene library):
// each textureInfo becomes a scene::TextureMap (texture, texCoord, KHR_texture_transform,
// normal scale or occlusion strength), baseColorFactor's alpha and alphaMode the
// material's alpha (docs/scene_format.md, "Textures and vertex colours").
#pragma once

#include "gltf/gltf_texture.h"
#include "scene/scene.h"

#include <tiny_gltf.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace vkphong::import {

// KHR_texture_transform's offset, rotation and scale as the uv matrix T * R * S, R the
// rotation the extension's example and its implementations use: u' = u cos r + v sin r,
// v' = -u sin r + v cos r (counter-clockwise in uv space, where v points down; the
// extension's GLSL listing read column-major turns the other way, glTF issue 1563).
glm::mat3 uvTransform(glm::vec2 offset, float rotation, glm::vec2 scale);

class MaterialMaps {
public:
    MaterialMaps(GltfTextures& textures, std::string file, std::vector<std::string>& warnings)
        : textures_(textures), file_(std::move(file)), warnings_(warnings) {}

    // Adds m's maps (base colour, emissive, occlusion, normal, metallic-roughness) and
    // alpha to `out`, made by phongFromGltf; `where` is "materials[N]". A map whose image
    // is missing or undecodable is left off (GltfTextures warns).
    void add(const tinygltf::Material& m, const std::string& where, scene::Material& out);

    // The warnings about the whole file: texCoord sets past 1 (sampled as TEXCOORD_0).
    void addWarnings() const;

private:
    std::optional<scene::TextureMap> map(int index, int texCoord, const tinygltf::ExtensionMap& extensions,
                                         const std::string& where, bool srgb);

    GltfTextures& textures_;
    std::string file_;
    std::vector<std::string>& warnings_;
    std::size_t otherTexCoords_ = 0;
};

}  // namespace vkphong::import
