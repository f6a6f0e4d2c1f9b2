#include "frame.h"

#include "scene/camera_projection.h"
#include "scene/matrix_stack.h"

#include <stdexcept>
#include <string>

namespace vkphong::render {

shader::FrameUniforms makeFrameUniforms(const scene::Scene& scene, float aspect, ShadingOptions shading) {
    return makeFrameUniforms(scene, scene.camera, aspect, shading);
}

shader::FrameUniforms makeFrameUniforms(const scene::Scene& scene, const scene::Camera& cam, float aspect,
                                        ShadingOptions shading) {
    static_assert(scene::kMaxLights == VKPHONG_MAX_LIGHTS, "the loader's limit is the shader's");
    if (scene.lights.size() > VKPHONG_MAX_LIGHTS) throw std::invalid_argument("more lights than the renderer has slots for");
    shader::FrameUniforms frame{};
    frame.view = scene::lookAt(cam.eye, cam.center, cam.up);
    frame.projection = scene::projectionMatrix(cam, aspect);
    frame.eye = scene::homogeneousEye(cam);
    frame.ambient = glm::vec4(scene.ambient, 0.0f);
    frame.counts = glm::uvec4(static_cast<std::uint32_t>(scene.lights.size()), static_cast<std::uint32_t>(shading.mode),
                              static_cast<std::uint32_t>(shading.interpolation),
                              static_cast<std::uint32_t>(shading.term));
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        // Lights are fixed in world space; the loader has normalised to_light.
        frame.lights[i].toLight = glm::vec4(scene.lights[i].toLight, 0.0f);
        frame.lights[i].intensity = glm::vec4(scene.lights[i].intensity, 0.0f);
    }
    return frame;
}

}  // namespace vkphong::render
