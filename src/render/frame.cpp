#include "render/frame.h"

#include "scene/camera_projection.h"
#include "scene/matrix_stack.h"
#include "scene/traverse.h"

#include <cmath>

#include <stdexcept>
#include <string>

namespace vkphong::render {

shader::GpuLight toGpu(const scene::Light& light) {
    using Type = scene::Light::Type;
    shader::GpuLight out{};
    const bool positional = light.type != Type::Directional;
    out.toLight = positional ? glm::vec4(light.position, 1.0f) : glm::vec4(light.toLight, 0.0f);
    out.intensity = glm::vec4(light.intensity, light.exponent);
    const bool cone = light.type == Type::Spot && light.cutoff != scene::kNoCone;
    out.spot = glm::vec4(light.direction, cone ? std::cos(glm::radians(light.cutoff)) : -2.0f);
    out.attenuation = glm::vec4(positional ? light.attenuation : glm::vec3(1.0f, 0.0f, 0.0f), 0.0f);
    return out;
}

// A light of the camera light kit (Light::followsCamera) from eye space into world space.
scene::Light placedFromEye(scene::Light light, const glm::mat4& eyeToWorld) {
    const glm::mat3 turn(eyeToWorld);
    light.toLight = glm::normalize(turn * light.toLight);
    light.direction = glm::normalize(turn * light.direction);
    light.position = glm::vec3(eyeToWorld * glm::vec4(light.position, 1.0f));
    return light;
}

PreparedFrame prepareFrame(const scene::Scene& scene, const scene::Pose& pose, float aspect, ShadingOptions shading) {
    PreparedFrame frame;
    frame.lights = scene.lights;  // traverse appends the nodes' lamps
    const glm::mat4 eyeToWorld = glm::inverse(scene::lookAt(pose.camera.eye, pose.camera.center, pose.camera.up));
    for (scene::Light& light : frame.lights)
        if (light.followsCamera) light = placedFromEye(light, eyeToWorld);
    scene::MatrixStack stack;
    frame.draws = scene::traverse(scene, pose.parameters, stack, &frame.lights);
    frame.uniforms = makeFrameUniforms(scene, pose.camera, aspect, shading, frame.lights);
    frame.uniforms.time = pose.time;  // the clock a shader reads; the frame index is the caller's
    return frame;
}

shader::FrameUniforms makeFrameUniforms(const scene::Scene& scene, const scene::Camera& cam, float aspect,
                                        ShadingOptions shading, std::span<const scene::Light> lights) {
    static_assert(scene::kMaxLights == VKPHONG_MAX_LIGHTS, "the loader's limit is the shader's");
    if (lights.size() > VKPHONG_MAX_LIGHTS) throw std::invalid_argument("more lights than the renderer has slots for");
    shader::FrameUniforms frame{};
    frame.view = scene::lookAt(cam.eye, cam.center, cam.up);
    frame.projection = scene::projectionMatrix(cam, aspect);
    frame.eye = scene::homogeneousEye(cam);
    frame.ambient = glm::vec4(scene.ambient, 0.0f);
    frame.counts = glm::uvec4(static_cast<std::uint32_t>(lights.size()), static_cast<std::uint32_t>(shading.mode),
                              static_cast<std::uint32_t>(shading.interpolation),
                              static_cast<std::uint32_t>(shading.term));
    for (std::size_t i = 0; i < lights.size(); ++i) frame.lights[i] = toGpu(lights[i]);
    return frame;
}

}  // namespace vkphong::render
