#include "render/material_maps.h"

namespace vkphong::render {
namespace {

// uvTransform's first two rows (glm is column-major: t[column][row]), the texCoord and
// strength in the fourth components.
shader::GpuTextureMap toGpu(const std::optional<scene::TextureMap>& map) {
    if (!map) return {glm::vec4(1.0f, 0.0f, 0.0f, 0.0f), glm::vec4(0.0f, 1.0f, 0.0f, 1.0f)};
    const glm::mat3& t = map->uvTransform;
    return {glm::vec4(t[0][0], t[1][0], t[2][0], float(map->texCoord)),
            glm::vec4(t[0][1], t[1][1], t[2][1], map->strength)};
}

}  // namespace

std::array<std::optional<scene::TextureMap>, kMapCount> mapsOf(const scene::Material& m) {
    return {m.texture, m.emissiveMap, m.occlusionMap, m.normalMap,
            m.metallicRoughness ? std::optional(m.metallicRoughness->map) : std::nullopt};
}

uint32_t mapBits(const scene::Material& m) {
    static_assert(MAP_BASE_COLOR == 1u << BINDING_BASE_COLOR_TEXTURE && MAP_EMISSIVE == 1u << BINDING_EMISSIVE_TEXTURE &&
                      MAP_OCCLUSION == 1u << BINDING_OCCLUSION_TEXTURE && MAP_NORMAL == 1u << BINDING_NORMAL_TEXTURE &&
                      MAP_METALLIC_ROUGHNESS == 1u << BINDING_METALLIC_ROUGHNESS_TEXTURE,
                  "bit i is the map at binding i");
    uint32_t bits = 0;
    const auto maps = mapsOf(m);
    for (std::size_t i = 0; i < maps.size(); ++i)
        if (maps[i]) bits |= 1u << i;
    return bits;
}

uint32_t alphaModeOf(const scene::Material& m) {
    switch (m.alphaMode) {
    case scene::AlphaMode::Mask: return ALPHA_MASK;
    case scene::AlphaMode::Blend: return ALPHA_BLEND;
    case scene::AlphaMode::Opaque: break;
    }
    return ALPHA_OPAQUE;
}

shader::GpuMaterialMaps toGpuMaps(const scene::Material& m) {
    const auto maps = mapsOf(m);
    shader::GpuMaterialMaps out{toGpu(maps[0]), toGpu(maps[1]), toGpu(maps[2]), toGpu(maps[3]), toGpu(maps[4]),
                                glm::vec4(1.0f, 1.0f, 1.0f, m.alpha), glm::vec4(1.0f, 1.0f, m.alphaCutoff, 0.0f)};
    if (m.metallicRoughness) {
        out.base = glm::vec4(m.metallicRoughness->base, m.alpha);
        out.factors.x = m.metallicRoughness->metallic;
        out.factors.y = m.metallicRoughness->roughness;
    }
    return out;
}

}  // namespace vkphong::render
