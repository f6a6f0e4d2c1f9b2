// The order a frame's draws are recorded in (docs/scene_format.md, "Alpha"): the opaque
// and masked draws first, as listed; then the blended ones back to front, each by the
// view-space depth of its mesh's bounds centre through its model matrix. A per-draw
// sort, not per triangle: an approximation (intersecting or nested blended meshes can
// be drawn in the wrong order), as most real-time glTF viewers make it.
#pragma once

#include "scene/traverse.h"

#include <cstddef>
#include <functional>
#include <glm/glm.hpp>
#include <vector>

namespace vkphong::render {

// Indices into `draws`, in drawing order. Ties keep the list's order, so every part of a
// frame (render/frame_parts.h) sees the same order.
// `blended`: whether a draw's material blends; `centre`: its mesh's bounds centre.
std::vector<std::size_t> drawOrder(const scene::DrawList& draws, const std::function<bool(const scene::Draw&)>& blended,
                                   const std::function<glm::vec3(const scene::Draw&)>& centre, const glm::mat4& view);

// 0, 1, ..., count - 1: the order when no draw blends.
std::vector<std::size_t> listOrder(std::size_t count);

}  // namespace vkphong::render
