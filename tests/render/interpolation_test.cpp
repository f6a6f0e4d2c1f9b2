// Flat, Gouraud and Phong interpolation against the same on the CPU. On a flat face
// the three agree (one normal, and with directional lights the diffuse colour is
// constant); on the built-in sphere each pixel of the centre row is compared with the
// mesh itself: the CPU casts the pixel's ray, finds the triangle and its barycentric
// weights, and evaluates the equation
//   phong:   at the pixel, with the interpolated normal normalised;
//   gouraud: at the three vertices (clamped, as OpenGL does), weighted;
//   flat:    at the pixel, with the triangle's own normal.
#include "gpu_environment.h"
#include "phong_reference.h"
#include "scene_text.h"

#include "scenefile/loader.h"
#include "scene/matrix_stack.h"
#include "scene/mesh.h"
#include "scene/traverse.h"

#include <cmath>
#include <optional>

namespace vkphong::test {
namespace {

using render::Interpolation;
using render::ShadingMode;

constexpr uint32_t kSize = 129;  // odd: the centre row's pixel centres lie in the plane y = 0

scene::Scene load(const SceneText& text) { return scenefile::parseScene(text.json(), "test.json"); }

Pixels renderWith(const SceneText& text, ShadingMode mode, Interpolation interpolation, uint32_t size = kSize) {
    return renderJson(text.json(), {.width = size, .height = size, .mode = mode, .interpolation = interpolation});
}

class InterpolationProbe : public ValidatedTest {};

TEST_F(InterpolationProbe, allThreeAgreeOnAFlatFace) {
    // Two faces of a turned box under two directional lights: N is the face normal
    // everywhere, so lighting per vertex, per fragment or per face is the same colour.
    SceneText text;
    text.lights = R"({ "type": "directional", "to_light": [0.3, 0.2, 1], "intensity": [0.6, 0.5, 0.4] },
                     { "type": "directional", "to_light": [-1, 0.5, 0.2], "intensity": [0.3, 0.4, 0.5] })";
    text.children = node(R"([ { "rotate": { "angle": 35, "axis": [0, 1, 0] } }, { "scale": [2, 2, 2] } ])");
    const scene::Scene s = load(text);
    const Pixels phong = renderWith(text, ShadingMode::Diffuse, Interpolation::Phong, 64);
    const glm::vec3 N = glm::vec3(std::sin(glm::radians(35.0f)), 0, std::cos(glm::radians(35.0f)));
    EXPECT_TRUE(near(phong.center(), toUnorm8(phongDiffuse(s.materials[0], s, N))));
    for (Interpolation other : {Interpolation::Gouraud, Interpolation::Flat}) {
        const Pixels p = renderWith(text, ShadingMode::Diffuse, other, 64);
        int worst = 0;
        for (std::size_t i = 0; i < p.rgba.size(); ++i) worst = std::max(worst, std::abs(p.rgba[i] - phong.rgba[i]));
        EXPECT_LE(worst, 1) << render::interpolationName(other);
    }
}

TEST_F(InterpolationProbe, flatAndPhongAgreeOnAFlatFaceWithSpecular) {
    // Per face and per fragment both light each fragment with its own V; on a flat face
    // N is the same too. (Gouraud does not agree here: V varies across the face and the
    // highlight is not linear in it.)
    SceneText text;
    text.materials = R"("m": { "ke": [0, 0, 0], "ka": [0.2, 0.2, 0.2], "kd": [0.4, 0.3, 0.2],
                               "ks": [0.5, 0.5, 0.5], "shininess": 8 })";
    text.children = node(R"([ { "rotate": { "angle": 20, "axis": [0, 1, 0] } }, { "scale": [2, 2, 2] } ])");
    const Pixels phong = renderWith(text, ShadingMode::Phong, Interpolation::Phong, 64);
    const Pixels flat = renderWith(text, ShadingMode::Phong, Interpolation::Flat, 64);
    int worst = 0;
    for (std::size_t i = 0; i < flat.rgba.size(); ++i) worst = std::max(worst, std::abs(flat.rgba[i] - phong.rgba[i]));
    EXPECT_LE(worst, 1);
}

// The sphere's triangles in world space.
struct Triangle {
    glm::vec3 P[3], N[3];
};

std::vector<Triangle> worldTriangles(const scene::Scene& s) {
    scene::MatrixStack stack;
    const scene::DrawList draws = scene::traverse(s, s.parameterValues(), stack);
    const scene::Mesh mesh = scene::makeSphere();  // what "sphere" draws
    std::vector<Triangle> triangles;
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
        Triangle t;
        for (int k = 0; k < 3; ++k) {
            const scene::Vertex& v = mesh.vertices[mesh.indices[i + std::size_t(k)]];
            t.P[k] = glm::vec3(draws[0].model * glm::vec4(v.position, 1.0f));
            t.N[k] = draws[0].normal * v.normal;
        }
        triangles.push_back(t);
    }
    return triangles;
}

struct Hit {
    const Triangle* triangle;
    glm::vec3 P;  // the point the pixel sees
    glm::vec3 b;  // barycentric weights of the triangle's vertices
};

// The nearest front triangle along the ray (Moller-Trumbore).
std::optional<Hit> cast(const std::vector<Triangle>& triangles, glm::vec3 origin, glm::vec3 dir) {
    std::optional<Hit> best;
    float bestT = INFINITY;
    for (const Triangle& t : triangles) {
        const glm::vec3 e1 = t.P[1] - t.P[0], e2 = t.P[2] - t.P[0];
        const glm::vec3 p = glm::cross(dir, e2);
        const float det = glm::dot(e1, p);
        if (det <= 1e-12f) continue;  // back face or edge-on
        const glm::vec3 q = origin - t.P[0];
        const float u = glm::dot(q, p) / det;
        const glm::vec3 r = glm::cross(q, e1);
        const float v = glm::dot(dir, r) / det, dist = glm::dot(e2, r) / det;
        if (u < 0 || v < 0 || u + v > 1 || dist <= 0 || dist >= bestT) continue;
        bestT = dist;
        best = Hit{&t, origin + dist * dir, {1 - u - v, u, v}};
    }
    return best;
}

glm::vec3 expected(const scene::Scene& s, const Hit& hit, Interpolation interpolation) {
    const scene::Material& m = s.materials[0];
    const Triangle& t = *hit.triangle;
    const glm::vec3 eye = s.camera.eye;
    const glm::vec3 smooth = glm::normalize(hit.b[0] * t.N[0] + hit.b[1] * t.N[1] + hit.b[2] * t.N[2]);
    switch (interpolation) {
    case Interpolation::Phong: return illuminate(m, s, smooth, glm::normalize(eye - hit.P), ShadingMode::Phong);
    case Interpolation::Gouraud: {
        glm::vec3 I(0.0f);
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 Ik = illuminate(m, s, glm::normalize(t.N[k]), glm::normalize(eye - t.P[k]),
                                            ShadingMode::Phong);
            I += hit.b[k] * glm::clamp(Ik, 0.0f, 1.0f);
        }
        return I;
    }
    case Interpolation::Flat: {
        glm::vec3 face = glm::normalize(glm::cross(t.P[1] - t.P[0], t.P[2] - t.P[0]));
        if (glm::dot(face, smooth) < 0) face = -face;
        return illuminate(m, s, face, glm::normalize(eye - hit.P), ShadingMode::Phong);
    }
    }
    return {};
}

// A shiny sphere of radius 1, turned by half a slice and half a stack so the
// highlight of the light behind the eye falls between vertices, not on one.
SceneText shinySphere() {
    SceneText text;
    text.materials = R"("m": { "ke": [0, 0, 0], "ka": [0.1, 0.1, 0.1], "kd": [0.45, 0.3, 0.2],
                               "ks": [0.5, 0.5, 0.5], "shininess": 32 })";
    text.ambient = "[0.2, 0.2, 0.2]";
    text.lights = R"({ "type": "directional", "to_light": [-0.3, 0, 1], "intensity": [1, 1, 1] })";
    text.children = node(R"([ { "rotate": { "angle": 3.75, "axis": [1, 0, 0] } },
                              { "rotate": { "angle": 3.75, "axis": [0, 1, 0] } },
                              { "scale": [2, 2, 2] } ])", "sphere");
    return text;
}

TEST_F(InterpolationProbe, sphereMatchesTheMeshLitEachWay) {
    const SceneText text = shinySphere();
    const scene::Scene s = load(text);
    const std::vector<Triangle> triangles = worldTriangles(s);
    const float tanHalf = std::tan(glm::radians(s.camera.fovy) / 2.0f);
    const uint32_t row = kSize / 2;
    struct Probe {
        uint32_t x;
        Hit hit;
    };
    std::vector<Probe> probes;
    for (uint32_t x = 0; x < kSize; ++x) {
        const float ndcX = (float(x) + 0.5f) / float(kSize) * 2.0f - 1.0f;
        const glm::vec3 dir = glm::normalize(glm::vec3(ndcX * tanHalf, 0.0f, -1.0f));  // camera looks down -z
        const std::optional<Hit> hit = cast(triangles, s.camera.eye, dir);
        // Away from edges, where the rasteriser's snapped vertices could pick the other
        // triangle.
        if (hit && std::min({hit->b.x, hit->b.y, hit->b.z}) > 0.03f) probes.push_back({x, *hit});
    }
    ASSERT_GT(probes.size(), 60u);

    glm::ivec3 cpu[3][kSize], gpu[3][kSize];
    constexpr int kFlat = 0, kGouraud = 1, kPhong = 2;
    const Interpolation modes[3] = {Interpolation::Flat, Interpolation::Gouraud, Interpolation::Phong};
    for (int i = 0; i < 3; ++i) {
        const Pixels p = renderWith(text, ShadingMode::Phong, modes[i]);
        for (const Probe& probe : probes) {
            cpu[i][probe.x] = toUnorm8(expected(s, probe.hit, modes[i]));
            gpu[i][probe.x] = p.at(probe.x, row);
            EXPECT_TRUE(near(gpu[i][probe.x], cpu[i][probe.x]))
                << render::interpolationName(modes[i]) << " at x = " << probe.x;
        }
    }
    // Where the math says they differ, they do. The highlight's peak lies between
    // vertices: per fragment it is there (R = V somewhere near the middle of the row),
    // per vertex it is missed, only smeared in from the vertices around it.
    const auto peak = [&](int mode) {
        int red = 0;
        for (const Probe& probe : probes) red = std::max(red, gpu[mode][probe.x].r);
        return red;
    };
    EXPECT_GT(peak(kPhong) - peak(kGouraud), 40);
    // Near the silhouette the faces turn fastest: one normal per face is visibly off
    // from the smooth one, in steps.
    int silhouetteGap = 0;
    for (std::size_t k = probes.size() - 10; k < probes.size(); ++k) {
        const uint32_t x = probes[k].x;
        silhouetteGap = std::max(silhouetteGap, std::abs(gpu[kFlat][x].r - gpu[kPhong][x].r));
    }
    EXPECT_GT(silhouetteGap, 4);
    // And across the row every pair differs by more than a few units somewhere.
    for (int i = 0; i < 3; ++i) {
        for (int j = i + 1; j < 3; ++j) {
            int gap = 0;
            for (const Probe& probe : probes) {
                const glm::ivec3 d = glm::abs(gpu[i][probe.x] - gpu[j][probe.x]);
                gap = std::max({gap, d.r, d.g, d.b});
            }
            EXPECT_GT(gap, 8) << render::interpolationName(modes[i]) << " vs " << render::interpolationName(modes[j]);
        }
    }
}

}  // namespace
}  // namespace vkphong::test
