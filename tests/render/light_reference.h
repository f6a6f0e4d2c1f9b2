// The closed forms of OpenGL's positional lights (GL 2.1, section 2.14.1), written on
// the CPU independently of shaders/lighting.glsl, and the camera geometry the probes
// need to know which world point a pixel sees (or which pixel sees a world point).
#pragma once

#include "scene_text.h"

#include "render/frame.h"
#include "scenefile/loader.h"
#include "scene/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <glm/glm.hpp>
#include <optional>
#include <string>

namespace vkphong::test {

// att = 1 / (k0 + k1 d + k2 d^2)
inline float attenuation(glm::vec3 k, float d) { return 1.0f / (k.x + k.y * d + k.z * d * d); }

// The closed form's spot factor for the lit point P: max(0, -L.D)^exponent inside the
// cone, 0 outside it, 1 for a point light or a cutoff of 180.
inline float spotFactor(const scene::Light& light, glm::vec3 P) {
    if (light.type != scene::Light::Type::Spot || light.cutoff == 180.0f) return 1.0f;
    const float c = glm::dot(glm::normalize(P - light.position), light.direction);
    if (c < std::cos(glm::radians(light.cutoff))) return 0.0f;
    return light.exponent == 0.0f ? 1.0f : std::pow(std::max(0.0f, c), light.exponent);
}

// ke + ka La + att spot kd Ld max(0, N.L) at P on the plane y = 0 (N = +y) under the
// scene's positional lights (materials[0]).
inline glm::vec3 diffuseOnGround(const scene::Scene& s, glm::vec3 P) {
    const scene::Material& m = s.materials.at(0);
    glm::vec3 I = m.ke + m.ka * s.ambient;
    for (const scene::Light& light : s.lights) {
        const glm::vec3 toLight = light.position - P;
        const float d = glm::length(toLight);
        I += m.kd * light.intensity * std::max(0.0f, toLight.y / d) * attenuation(light.attenuation, d) *
             spotFactor(light, P);
    }
    return I;
}

// The unit vector at `degrees` from `from` towards `towards` (both unit, perpendicular).
inline glm::vec3 turnedTowards(glm::vec3 from, glm::vec3 towards, float degrees) {
    return std::cos(glm::radians(degrees)) * from + std::sin(glm::radians(degrees)) * towards;
}

// The projection times view matrix the renderer uses for `scene` at width / height.
inline glm::mat4 viewProjection(const scene::Scene& scene, std::uint32_t width, std::uint32_t height) {
    const shader::FrameUniforms f = render::prepareFrame(scene, scene::filePose(scene), float(width) / float(height), {}).uniforms;
    return f.projection * f.view;
}

// Where the ray through pixel (x, y)'s centre meets the plane y = planeY (world space).
// Vulkan's framebuffer row 0 is NDC y = -1 (vkphong's projection flips y).
inline glm::vec3 seenOnPlane(const scene::Scene& scene, std::uint32_t width, std::uint32_t height, std::uint32_t x,
                             std::uint32_t y, float planeY = 0.0f) {
    const glm::mat4 inverse = glm::inverse(viewProjection(scene, width, height));
    const float nx = 2.0f * (float(x) + 0.5f) / float(width) - 1.0f;
    const float ny = 2.0f * (float(y) + 0.5f) / float(height) - 1.0f;
    const glm::vec4 a = inverse * glm::vec4(nx, ny, 0.2f, 1.0f), b = inverse * glm::vec4(nx, ny, 0.8f, 1.0f);
    const glm::vec3 p = glm::vec3(a) / a.w, q = glm::vec3(b) / b.w;
    return p + (q - p) * ((planeY - p.y) / (q.y - p.y));
}

// The pixel (column, row, fractional) whose centre is nearest the projection of `world`.
inline glm::vec2 pixelOf(const scene::Scene& scene, std::uint32_t width, std::uint32_t height, glm::vec3 world) {
    const glm::vec4 clip = viewProjection(scene, width, height) * glm::vec4(world, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {(ndc.x + 1.0f) * 0.5f * float(width) - 0.5f, (ndc.y + 1.0f) * 0.5f * float(height) - 0.5f};
}

inline std::string json(glm::vec3 v) {
    char text[96];
    std::snprintf(text, sizeof text, "[%.9g, %.9g, %.9g]", double(v.x), double(v.y), double(v.z));
    return text;
}

inline std::string pointLight(glm::vec3 position, glm::vec3 k, const std::string& intensity = "[0.8, 0.6, 0.4]") {
    return R"({ "type": "point", "position": )" + json(position) + R"(, "attenuation": )" + json(k) +
           R"(, "intensity": )" + intensity + " }";
}

// The ground probes' camera: straight down at the origin from (0, 6, 0).
inline const glm::vec3 kGroundEye{0, 6, 0};

// A 20 x 20 plane in y = 0 seen from straight above; `lights` is the lights' JSON.
inline SceneText groundUnder(const std::string& lights) {
    SceneText text;
    text.eye = json(kGroundEye);
    text.up = "[0, 0, -1]";
    text.lights = lights;
    text.children = node(R"([ { "scale": [20, 1, 20] } ])", "plane");
    return text;
}

inline scene::Scene parseText(const SceneText& text) { return scenefile::parseScene(text.json(), "test.json"); }

// Writes an OBJ of a square of side `size` in the plane y = 0, centred at the origin,
// cut into cells x cells quads (two triangles each) with normal +y, so Gouraud shading
// samples the light at (cells + 1)^2 vertices, one of them the origin when cells is even.
inline void writeGridObj(const std::filesystem::path& file, float size, int cells) {
    std::ofstream out(file);
    for (int j = 0; j <= cells; ++j)
        for (int i = 0; i <= cells; ++i)
            out << "v " << size * (float(i) / float(cells) - 0.5f) << " 0 " << size * (float(j) / float(cells) - 0.5f)
                << "\n";
    out << "vn 0 1 0\n";
    const auto at = [cells](int i, int j) { return std::to_string(j * (cells + 1) + i + 1) + "//1"; };
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i)  // counter-clockwise seen from +y
            out << "f " << at(i, j) << " " << at(i, j + 1) << " " << at(i + 1, j + 1) << " " << at(i + 1, j) << "\n";
}

}  // namespace vkphong::test
