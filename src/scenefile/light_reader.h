// A light of the scene file (internal to the loader): "directional", "point" or "spot"
// with OpenGL's fields and ranges (docs/scene_format.md, "Point and spot lights").
#pragma once

#include "json_reader.h"

namespace vkphong::scenefile {

// Intensities (Ld, La): three finite numbers >= 0, above 1 too.
glm::vec3 readIntensity(const Reader& r);

// Refuses what GL would not take: a zero direction, cutoff outside 0..90 (other than
// 180), exponent outside 0..128, negative or all-zero attenuation.
scene::Light readLight(const Reader& r);

}  // namespace vkphong::scenefile
