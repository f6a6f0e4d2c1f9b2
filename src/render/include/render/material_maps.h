// A scene::Material's maps as the shaders take them (shaders/shared.h): which it has (the
// MAP_* bitmask, a specialization constant), the texture each map binding samples, and
// the GpuMaterialMaps row of the MaterialMaps buffer (docs/scene_format.md, "Material maps").
#pragma once

#include "shared.h"

#include "scene/scene.h"

#include <array>
#include <cstdint>
#include <optional>

namespace vkphong::render {

// The maps in set 1's binding order: base colour, emissive, occlusion, normal,
// metallic-roughness (BINDING_*_TEXTURE 0..4).
inline constexpr std::size_t kMapCount = 5;

// MAP_* of the maps `m` has.
uint32_t mapBits(const scene::Material& m);

// Each binding's map, none where the material has none.
std::array<std::optional<scene::TextureMap>, kMapCount> mapsOf(const scene::Material& m);

// shared.h's ALPHA_* of m.alphaMode.
uint32_t alphaModeOf(const scene::Material& m);

shader::GpuMaterialMaps toGpuMaps(const scene::Material& m);

}  // namespace vkphong::render
