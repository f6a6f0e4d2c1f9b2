// Per-frame uniforms from the scene: camera matrices, La, the lights, and the shading
// choices (mode, interpolation, term), which also select the specialised pipeline.
#pragma once

#include "shading.h"
#include "shared.h"

#include "scene/scene.h"

namespace vkphong::render {

shader::FrameUniforms makeFrameUniforms(const scene::Scene& scene, float aspect, ShadingOptions shading);

// The same seen through `camera` instead of the scene's (the viewer's orbit camera).
shader::FrameUniforms makeFrameUniforms(const scene::Scene& scene, const scene::Camera& camera, float aspect,
                                        ShadingOptions shading);

}  // namespace vkphong::render
