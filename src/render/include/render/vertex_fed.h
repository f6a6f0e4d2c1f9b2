// Vertex-fed draws: per-draw data for the vertex stage only, where the scene allows it.
//
// Every draw pushes its DrawPush (the lecture's model and normal matrices, the material).
// On lavapipe (Mesa 22.3) a push that includes the fragment stage, and any storage buffer
// the fragment stage may read, make llvmpipe snapshot its whole fragment state, 33 KB,
// into the frame's memory once per draw (docs/performance.md, "Where a draw's time goes
// on lavapipe"). A vertex-fed renderer declares the push constants and the material
// buffers for the vertex stage only and draws with the vertex-fed built-in pairs
// (shaders/varyings.glsl's VERTEX_FED): their fragment shader takes the material and
// twoSided from the vertex shader as flat inputs, so it reads neither. The image is the
// same; the draws are still one push and one vkCmdDrawIndexed each.
#pragma once

#include "scene/scene.h"

namespace vkphong::render {

// Whether every material of `scene` is opaque and without maps: only such draws can be
// vertex-fed (maps and alpha read the MaterialMaps buffer in the fragment shader).
bool plainMaterials(const scene::Scene& scene);

}  // namespace vkphong::render
