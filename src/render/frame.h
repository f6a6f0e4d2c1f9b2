// Per-frame uniforms from the scene: camera matrices, La, the lights, the mode.
#pragma once

#include "shading.h"
#include "shared.h"

#include "scene/scene.h"

namespace vkphong::render {

shader::FrameUniforms makeFrameUniforms(const scene::Scene& scene, float aspect, ShadingMode mode);

// The same seen through `camera` instead of the scene's (the viewer's orbit camera).
shader::FrameUniforms makeFrameUniforms(const scene::Scene& scene, const scene::Camera& camera, float aspect,
                                        ShadingMode mode);

}  // namespace vkphong::render
