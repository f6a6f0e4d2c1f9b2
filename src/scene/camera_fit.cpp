#include "scene/camera_fit.h"

#include "scene/traverse.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vkphong::scene {
namespace {

constexpr float kSpare = 0.01f;             // near and far keep 1% clear of the sphere
constexpr float kMinNearOverFar = 1e-4f;    // the depth range never spans more than this

// Each draw's vertices in world space, computed again for each pass rather than kept:
// a million-vertex model's copy was 24 MiB of memory first touched (docs/performance.md).
template <typename Visit>
void forEachDrawnPoint(const Scene& scene, const DrawList& draws, Visit visit) {
    for (const Draw& d : draws) {
        const glm::dmat4 model(d.model);
        for (const Vertex& v : scene.meshes.at(d.mesh).vertices) {
            visit(glm::dvec3(model * glm::dvec4(glm::dvec3(v.position), 1.0)));
        }
    }
}

}  // namespace

std::optional<BoundingSphere> drawnBounds(const Scene& scene, std::span<const float> parameters) {
    MatrixStack stack;
    const DrawList draws = traverse(scene, parameters, stack);
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    bool any = false;
    forEachDrawnPoint(scene, draws, [&](const glm::dvec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
        any = true;
    });
    if (!any) return std::nullopt;
    const glm::dvec3 center = 0.5 * (lo + hi);
    double radius = 0.0;
    forEachDrawnPoint(scene, draws, [&](const glm::dvec3& p) { radius = std::max(radius, glm::distance(p, center)); });
    return BoundingSphere{glm::vec3(center), static_cast<float>(radius)};
}

Camera fitCamera(const Camera& camera, const BoundingSphere& sphere, float aspect) {
    const float radius = sphere.radius > 0.0f ? sphere.radius : 1.0f;
    // fovy * pi / 180, rounded twice: glm::radians rounds once and moves fitted cameras an ulp.
    const float halfV = camera.fovy * glm::pi<float>() / 180.0f / 2.0f;
    const float halfH = std::atan(aspect * std::tan(halfV));
    const float distance = radius / std::sin(std::min(halfV, halfH));
    const glm::vec3 forward = glm::normalize(camera.center - camera.eye);
    Camera out = camera;
    out.center = sphere.center;
    // Orthographic: the distance changes nothing in the image, but the eye stays where the
    // perspective fit puts it, outside the sphere and ready for a switch of projection.
    out.eye = sphere.center - forward * distance;
    // The view volume's height H and width H * aspect both at least the diameter.
    if (camera.projection == Camera::Projection::Orthographic) out.height = 2.0f * radius / std::min(1.0f, aspect);
    encloseSphere(out, BoundingSphere{sphere.center, radius});
    return out;
}

void encloseSphere(Camera& camera, const BoundingSphere& sphere) {
    const glm::vec3 forward = glm::normalize(camera.center - camera.eye);
    const float depth = glm::dot(sphere.center - camera.eye, forward);  // of the centre
    const float radius = sphere.radius > 0.0f ? sphere.radius : 1.0f;
    camera.far = std::max((depth + radius) * (1.0f + kSpare), radius * kSpare);
    camera.near = std::max((depth - radius) * (1.0f - kSpare), camera.far * kMinNearOverFar);
}

Camera fitSceneCamera(const Scene& scene, std::span<const float> parameters, float aspect) {
    const std::optional<BoundingSphere> bounds = drawnBounds(scene, parameters);
    return bounds ? fitCamera(scene.camera, *bounds, aspect) : scene.camera;
}

}  // namespace vkphong::scene
