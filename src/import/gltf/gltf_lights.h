// KHR_lights_punctual lights as vkphong node lights (internal to the scene library;
// docs/scene_format.md, "glTF lights"). A glTF light sits at its node's origin and
// points down the node's -z; it becomes a Light in that node's frame, which the
// traversal places with the node's matrix like any node light.
#pragma once

#include "scene/scene.h"

#include <optional>
#include <tiny_gltf.h>

namespace vkphong::import {

// glTF's photometric intensity (lux for directional, candela for point and spot) with
// the Lambertian 1/pi moved into Ld: Ld = color * intensity / pi, so that a diffuse
// surface comes out as a glTF viewer computes it before exposure and tone mapping.
// Point and spot lights fall off with the inverse square, attenuation (0, 0, 1).
// `range` is not representable (GL lights have none) and is ignored.
scene::Light lightFromGltf(const tinygltf::Light& light);

// GL's spot exponent approximating glTF's smooth falloff between the inner and outer
// cone angles (radians): the exponent e with cos(m)^e equal to glTF's factor t^2 at the
// middle angle m = (inner + outer) / 2, t = (cos m - cos outer) / (cos inner - cos outer);
// within [0, 128], GL's range.
float spotExponent(double inner, double outer);

// The node's extensions.KHR_lights_punctual.light, if it has one (checked by gltf_check).
std::optional<std::size_t> nodeLightIndex(const tinygltf::Node& node);

}  // namespace vkphong::import
