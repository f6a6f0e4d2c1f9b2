// The whole illumination model on the CPU, in the lecture's notation, with the same
// rules as shaders/lighting.glsl, so the probes compare pixels against the equation:
//     I = ke + ka La + sum over lights of (kd Ld max(0, N.L) + specular)
//     specular = ks Ld max(0, R.V)^n, R = 2 (N.L) N - L       (--shading phong)
//              = ks Ld max(0, N.H)^n, H = (L + V) / |L + V|   (--shading blinn)
// with no specular from a light behind the surface (N.L <= 0) and 0^0 = 1.
#pragma once

#include "render/shading.h"
#include "scene/scene.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace vkphong::test {

// max(0, c)^n, where 0^n is 0 for n > 0 and 1 for n == 0.
inline float specularPower(float c, float n) {
    if (c > 0.0f) return std::pow(c, n);
    return n == 0.0f ? 1.0f : 0.0f;
}

inline glm::vec3 specularPhong(const scene::Material& m, glm::vec3 Ld, glm::vec3 L, glm::vec3 N, glm::vec3 V) {
    if (glm::dot(N, L) <= 0.0f) return glm::vec3(0.0f);
    const glm::vec3 R = 2.0f * glm::dot(N, L) * N - L;
    return m.ks * Ld * specularPower(glm::dot(R, V), m.shininess);
}

inline glm::vec3 specularBlinn(const scene::Material& m, glm::vec3 Ld, glm::vec3 L, glm::vec3 N, glm::vec3 V) {
    if (glm::dot(N, L) <= 0.0f || glm::dot(L + V, L + V) == 0.0f) return glm::vec3(0.0f);
    const glm::vec3 H = glm::normalize(L + V);
    return m.ks * Ld * specularPower(glm::dot(N, H), m.shininess);
}

// I at a point with unit normal N seen from direction V (unit, towards the eye), for the
// terms `mode` includes and `term` keeps.
inline glm::vec3 illuminate(const scene::Material& m, const scene::Scene& s, glm::vec3 N, glm::vec3 V,
                            render::ShadingMode mode, render::Term term = render::Term::All) {
    using render::ShadingMode;
    using render::Term;
    const auto shows = [term](Term t) { return term == Term::All || term == t; };
    glm::vec3 I(0.0f);
    if (shows(Term::Emissive)) I += m.ke;
    if (mode >= ShadingMode::Ambient && shows(Term::Ambient)) I += m.ka * s.ambient;
    if (mode < ShadingMode::Diffuse) return I;
    for (const scene::Light& light : s.lights) {
        const glm::vec3 Ld = light.intensity, L = light.toLight;
        if (shows(Term::Diffuse)) I += m.kd * Ld * std::max(0.0f, glm::dot(N, L));
        if (mode == ShadingMode::Phong && shows(Term::Specular)) I += specularPhong(m, Ld, L, N, V);
        if (mode == ShadingMode::Blinn && shows(Term::Specular)) I += specularBlinn(m, Ld, L, N, V);
    }
    return I;
}

}  // namespace vkphong::test
