// How a camera frames a sphere, measured by projecting points on it through the same
// lookAt and projection matrices the renderer uses: what the fitting tests check.
#pragma once

#include "scene/camera_fit.h"
#include "scene/camera_projection.h"
#include "scene/matrix_stack.h"

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <numbers>

namespace vkphong::test {

// The largest |x| and |y| in normalized device coordinates of points on the sphere, and
// whether all of them lie between the near and far planes.
struct Extent {
    double x = 0.0, y = 0.0;
    bool depthInside = true;
};

inline Extent projectedExtent(const scene::Camera& c, const scene::BoundingSphere& s, float aspect) {
    const glm::dmat4 clip =
        glm::dmat4(scene::projectionMatrix(c, aspect)) * glm::dmat4(scene::lookAt(c.eye, c.center, c.up));
    Extent e;
    constexpr int kSteps = 720;  // half a degree: the extent's error is below 1e-4
    for (int i = 0; i <= kSteps / 2; ++i) {
        const double theta = std::numbers::pi * i / (kSteps / 2);
        for (int j = 0; j < kSteps; ++j) {
            const double phi = 2.0 * std::numbers::pi * j / kSteps;
            const glm::dvec3 p = glm::dvec3(s.center) + double(s.radius) * glm::dvec3(std::sin(theta) * std::cos(phi),
                                                                                      std::cos(theta),
                                                                                      std::sin(theta) * std::sin(phi));
            const glm::dvec4 q = clip * glm::dvec4(p, 1.0);
            e.x = std::max(e.x, std::abs(q.x / q.w));
            e.y = std::max(e.y, std::abs(q.y / q.w));
            e.depthInside = e.depthInside && q.w > 0.0 && q.z / q.w >= 0.0 && q.z / q.w <= 1.0;
        }
    }
    return e;
}

}  // namespace vkphong::test
