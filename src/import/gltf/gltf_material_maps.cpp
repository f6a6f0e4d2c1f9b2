#include "gltf/gltf_material_maps.h"

#include "gltf/gltf_material.h"

#include <algorithm>
#include <cmath>

namespace vkphong::import {
namespace {

// The number at `key` of a JSON object tinygltf keeps (gltf_check.cpp checked its type).
double numberOr(const tinygltf::Value& object, const char* key, double fallback) {
    return object.Has(key) ? object.Get(key).GetNumberAsDouble() : fallback;
}

glm::vec2 pairOr(const tinygltf::Value& object, const char* key, glm::vec2 fallback) {
    if (!object.Has(key)) return fallback;
    const tinygltf::Value& v = object.Get(key);
    return {float(v.Get(0).GetNumberAsDouble()), float(v.Get(1).GetNumberAsDouble())};
}

scene::AlphaMode alphaModeOf(const std::string& mode) {
    if (mode == "MASK") return scene::AlphaMode::Mask;
    if (mode == "BLEND") return scene::AlphaMode::Blend;
    return scene::AlphaMode::Opaque;
}

}  // namespace

glm::mat3 uvTransform(glm::vec2 offset, float rotation, glm::vec2 scale) {
    const float c = std::cos(rotation), s = std::sin(rotation);
    const glm::mat3 t(1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, offset.x, offset.y, 1.0f);  // column-major, as GLSL
    const glm::mat3 r(c, -s, 0.0f, s, c, 0.0f, 0.0f, 0.0f, 1.0f);
    const glm::mat3 sc(scale.x, 0.0f, 0.0f, 0.0f, scale.y, 0.0f, 0.0f, 0.0f, 1.0f);
    return t * r * sc;
}

std::optional<scene::TextureMap> MaterialMaps::map(int index, int texCoord, const tinygltf::ExtensionMap& extensions,
                                                   const std::string& where, bool srgb) {
    if (index < 0) return std::nullopt;
    const std::optional<std::uint32_t> texture = textures_.texture(index, where, srgb);
    if (!texture) return std::nullopt;
    scene::TextureMap out{*texture};
    if (const auto ext = extensions.find("KHR_texture_transform"); ext != extensions.end()) {  // an object (gltf_check.cpp)
        const tinygltf::Value& t = ext->second;
        out.uvTransform = uvTransform(pairOr(t, "offset", glm::vec2(0.0f)), float(numberOr(t, "rotation", 0.0)),
                                      pairOr(t, "scale", glm::vec2(1.0f)));
        texCoord = int(numberOr(t, "texCoord", texCoord));  // the extension's overrides the textureInfo's
    }
    if (texCoord > 1) ++otherTexCoords_;
    out.texCoord = texCoord == 1 ? 1u : 0u;
    return out;
}

void MaterialMaps::add(const tinygltf::Material& m, const std::string& where, scene::Material& out) {
    const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
    const std::string pbrAt = where + ".pbrMetallicRoughness.";
    const tinygltf::TextureInfo& base = pbr.baseColorTexture;
    out.texture = map(base.index, base.texCoord, base.extensions, pbrAt + "baseColorTexture", true);
    const tinygltf::TextureInfo& emissive = m.emissiveTexture;
    out.emissiveMap = map(emissive.index, emissive.texCoord, emissive.extensions, where + ".emissiveTexture", true);
    if (out.emissiveMap) out.ke = emissiveOf(m);
    const tinygltf::OcclusionTextureInfo& occlusion = m.occlusionTexture;
    out.occlusionMap = map(occlusion.index, occlusion.texCoord, occlusion.extensions, where + ".occlusionTexture", false);
    if (out.occlusionMap) out.occlusionMap->strength = float(std::clamp(occlusion.strength, 0.0, 1.0));
    const tinygltf::NormalTextureInfo& normal = m.normalTexture;
    out.normalMap = map(normal.index, normal.texCoord, normal.extensions, where + ".normalTexture", false);
    if (out.normalMap) out.normalMap->strength = float(normal.scale);
    const tinygltf::TextureInfo& mr = pbr.metallicRoughnessTexture;
    if (auto mrMap = map(mr.index, mr.texCoord, mr.extensions, pbrAt + "metallicRoughnessTexture", false)) {
        scene::MetallicRoughness factors{*mrMap};
        if (pbr.baseColorFactor.size() >= 3) {
            factors.base = glm::clamp(glm::vec3(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]), 0.0f, 1.0f);
        }
        factors.metallic = float(std::clamp(pbr.metallicFactor, 0.0, 1.0));
        factors.roughness = float(std::clamp(pbr.roughnessFactor, 0.0, 1.0));
        out.metallicRoughness = factors;
    }
    if (pbr.baseColorFactor.size() == 4) out.alpha = float(std::clamp(pbr.baseColorFactor[3], 0.0, 1.0));
    out.alphaMode = alphaModeOf(m.alphaMode);
    out.alphaCutoff = float(std::max(m.alphaCutoff, 0.0));
}

void MaterialMaps::addWarnings() const {
    if (otherTexCoords_ == 0) return;
    warnings_.push_back(file_ + ": " + std::to_string(otherTexCoords_) +
                        (otherTexCoords_ == 1 ? " map names" : " maps name") +
                        " a texCoord past 1 (vkphong reads TEXCOORD_0 and TEXCOORD_1): sampled with TEXCOORD_0");
}

}  // namespace vkphong::import
