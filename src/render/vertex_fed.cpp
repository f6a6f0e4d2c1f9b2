#include "render/vertex_fed.h"

#include "render/material_maps.h"

#include <algorithm>

namespace vkphong::render {

bool plainMaterials(const scene::Scene& scene) {
    return std::ranges::all_of(scene.materials, [](const scene::Material& m) {
        return m.alphaMode == scene::AlphaMode::Opaque && mapBits(m) == 0;
    });
}

}  // namespace vkphong::render
