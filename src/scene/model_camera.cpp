#include "scene/model_camera.h"

#include "scene/traverse.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vkphong::scene {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// A node matrix past the float range (a translation of 1e38 with a scale) leaves the eye,
// the view or the up not finite or degenerate: named here, not later as a bad --up.
void checkPlaced(const Camera& c, const ImportedCamera& camera, std::size_t index) {
    const glm::vec3 view = c.center - c.eye;
    const bool usable = finite(c.eye) && finite(c.center) && finite(c.up) && finite(view) && glm::length(view) > 0.0f &&
                        glm::length(glm::cross(glm::normalize(view), c.up)) > 1e-6f;
    if (!usable) {
        throw std::invalid_argument("camera " + std::to_string(index) + " (placed by the model's " + camera.node +
                                    "): its transform gives no usable view in float (an eye, direction or up that is "
                                    "not finite, or an up along the view)");
    }
}

}  // namespace

Camera modelCamera(const Scene& scene, std::size_t index, std::span<const float> values, const BoundingSphere& drawn) {
    if (!scene.modelCameras) throw std::invalid_argument("no model is imported, so there is no glTF camera");
    const auto& cameras = *scene.modelCameras;
    if (index >= cameras.size()) {
        const std::string count = cameras.empty()       ? std::string("no cameras")
                                  : cameras.size() == 1 ? std::string("1 camera")
                                                        : std::to_string(cameras.size()) + " cameras";
        throw std::invalid_argument("camera " + std::to_string(index) + " out of range (the first imported model has " +
                                    count + ")");
    }
    const std::optional<ImportedCamera>& camera = cameras[index];
    if (!camera) throw std::invalid_argument("camera " + std::to_string(index) + " is on no node of the model's scene");
    const glm::mat4 world = nodeMatrix(scene.root, camera->nodePath, values);
    // A glTF camera looks down its node's -z with +y up.
    Camera c;
    c.eye = glm::vec3(world * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    const glm::vec3 forward = glm::normalize(glm::mat3(world) * glm::vec3(0.0f, 0.0f, -1.0f));
    c.up = glm::normalize(glm::mat3(world) * glm::vec3(0.0f, 1.0f, 0.0f));
    c.center = c.eye + forward * std::max(glm::dot(drawn.center - c.eye, forward), camera->near);
    c.fovy = camera->fovy;
    if (camera->orthographic) {
        c.projection = Camera::Projection::Orthographic;
        c.height = camera->height;
    }
    if (camera->far) {
        c.near = camera->near;
        c.far = *camera->far;
    } else {  // an infinite glTF far plane: enclose what is drawn instead
        encloseSphere(c, drawn);
        c.near = camera->near;
        c.far = std::max(c.far, 2.0f * c.near);
    }
    checkPlaced(c, *camera, index);
    return c;
}

}  // namespace vkphong::scene
