// Per-frame uniforms from the scene: camera matrices, La, the lights, and the shading
// choices (mode, interpolation, term), which also select the specialised pipeline.
#pragma once

#include "shading.h"
#include "shared.h"

#include "scene/scene.h"

#include <span>

namespace vkphong::render {

// Seen through the scene's camera, lit by scene::worldLights at the parameters' values
// in the scene.
shader::FrameUniforms makeFrameUniforms(const scene::Scene& scene, float aspect, ShadingOptions shading);

// Seen through `camera` (the viewer's orbit camera) and lit by `lights`, in world space
// (scene::worldLights, or what a traversal placed).
shader::FrameUniforms makeFrameUniforms(const scene::Scene& scene, const scene::Camera& camera, float aspect,
                                        ShadingOptions shading, std::span<const scene::Light> lights);

// A light as the shaders read it (shared.h's GpuLight).
shader::GpuLight toGpu(const scene::Light& light);

}  // namespace vkphong::render
