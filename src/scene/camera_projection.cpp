#include "scene/camera_projection.h"

#include "scene/matrix_stack.h"

#include <cmath>

namespace vkphong::scene {

glm::mat4 projectionMatrix(const Camera& camera, float aspect) {
    if (camera.projection == Camera::Projection::Orthographic)
        return orthographic(camera.height, aspect, camera.near, camera.far);
    return perspective(camera.fovy, aspect, camera.near, camera.far);
}

glm::vec4 homogeneousEye(const Camera& camera) {
    if (camera.projection == Camera::Projection::Orthographic)
        return glm::vec4(glm::normalize(camera.eye - camera.center), 0.0f);
    return glm::vec4(camera.eye, 1.0f);
}

float viewHeightAtCenter(const Camera& camera) {
    if (camera.projection == Camera::Projection::Orthographic) return camera.height;
    return 2.0f * glm::distance(camera.eye, camera.center) * std::tan(glm::radians(camera.fovy) / 2.0f);
}

const char* projectionName(Camera::Projection projection) {
    return projection == Camera::Projection::Orthographic ? "orthographic" : "perspective";
}

}  // namespace vkphong::scene
