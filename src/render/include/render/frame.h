// Per-frame uniforms from the scene: camera matrices, La, the lights, and the shading
// choices (mode, interpolation, term), which also select the specialised pipeline.
#pragma once

#include "render/shading.h"
#include "shared.h"

#include "scene/pose.h"
#include "scene/scene.h"
#include "scene/traverse.h"

#include <span>
#include <vector>

namespace vkphong::render {

// What one frame draws: the draws, every light in world space (Scene::lights, those
// that follow the camera placed by the pose's view, then the nodes' lamps placed by the
// same walk) and the uniforms.
struct PreparedFrame {
    scene::DrawList draws;
    std::vector<scene::Light> lights;
    shader::FrameUniforms uniforms;
};

// The scene at `pose` (its parameters, seen through its camera): traverse, then the
// lights, then makeFrameUniforms, the step capture, batch and viewer share.
PreparedFrame prepareFrame(const scene::Scene& scene, const scene::Pose& pose, float aspect, ShadingOptions shading);

// Seen through `camera` and lit by `lights`, in world space (prepareFrame passes what its
// traversal placed; scene::worldLights gives the same).
shader::FrameUniforms makeFrameUniforms(const scene::Scene& scene, const scene::Camera& camera, float aspect,
                                        ShadingOptions shading, std::span<const scene::Light> lights);

// A light given in eye space (Light::followsCamera) placed in world space.
scene::Light placedFromEye(scene::Light light, const glm::mat4& eyeToWorld);

// A light as the shaders read it (shared.h's GpuLight).
shader::GpuLight toGpu(const scene::Light& light);

}  // namespace vkphong::render
