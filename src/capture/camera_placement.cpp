#include "camera_placement.h"

#include "capture/errors.h"

#include "scene/camera_fit.h"
#include "scene/model_camera.h"
#include "scenefile/model_scene.h"

#include <charconv>
#include <cmath>
#include <glm/geometric.hpp>

namespace vkphong::capture {
namespace {

bool parseFloat(std::string_view text, float& value) {
    if (text.starts_with('+')) text.remove_prefix(1);  // from_chars refuses a leading "+"
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return !text.empty() && error == std::errc() && end == text.data() + text.size() && std::isfinite(value);
}

// --ortho and --fovy: each sizes the view of one projection only, so together, or --fovy
// on an orthographic scene camera, they would say something the image does not show.
void applyProjectionOptions(const RenderOptions& options, scene::Camera& camera) {
    using Projection = scene::Camera::Projection;
    if (options.ortho) {
        if (options.fovy)
            throw UsageError({Field::Fovy, " and ", Field::Ortho, ": an orthographic view has no field of view (",
                              Field::Ortho, " gives its height)"});
        if (!(std::isfinite(*options.ortho) && *options.ortho > 0.0f))
            throw UsageError({Field::Ortho, ": the height must be a finite number greater than 0"});
        camera.projection = Projection::Orthographic;
        camera.height = *options.ortho;
    } else if (options.fovy) {
        if (camera.projection == Projection::Orthographic)
            throw UsageError({Field::Fovy, ": the scene's camera is orthographic (sized by its height, which ",
                              Field::Ortho, " replaces)"});
        camera.fovy = *options.fovy;
    }
    if (camera.projection == Projection::Perspective && !(camera.fovy > 0.0f && camera.fovy < 180.0f))
        throw UsageError({Field::Fovy, ": must be in (0, 180) degrees"});
}

// --gltf-camera N, placed by its node at the parameters' values after --set.
scene::Camera gltfCamera(const scene::Scene& scene, const scene::Pose& pose, uint32_t index,
                         const scene::BoundingSphere& drawn) {
    try {
        return scene::modelCamera(scene, index, pose.parameters, drawn);
    } catch (const std::invalid_argument& e) {
        throw UsageError({Field::GltfCamera, std::string(" ").append(std::to_string(index)) + ": " + scene.file.string() + ": " + e.what()});
    }
}

}  // namespace

glm::vec3 parseVector(Field field, const std::string& text) {
    glm::vec3 v{0.0f};
    std::string_view rest = text;
    for (int i = 0; i < 3; ++i) {
        const std::size_t comma = i < 2 ? rest.find(',') : std::string_view::npos;
        if ((i < 2 && comma == std::string_view::npos) || !parseFloat(rest.substr(0, comma), v[i]))
            throw UsageError({field, " " + text + ": expected X,Y,Z (three finite numbers)"});
        rest = i < 2 ? rest.substr(comma + 1) : std::string_view();
    }
    return v;
}

void applyCameraOptions(const RenderOptions& options, scene::Camera& camera) {
    if (!options.eye.empty()) camera.eye = parseVector(Field::Eye, options.eye);
    if (!options.center.empty()) camera.center = parseVector(Field::Center, options.center);
    if (!options.up.empty()) camera.up = parseVector(Field::Up, options.up);
    applyProjectionOptions(options, camera);
    if (camera.eye == camera.center) throw UsageError({Field::Eye, "/", Field::Center, ": the eye must differ from the centre"});
    const float sine = glm::length(glm::cross(glm::normalize(camera.center - camera.eye), camera.up));
    if (!(sine > 1e-6f * glm::length(camera.up))) {
        // Blames --up only when it was given: else the scene's or the model's camera is at fault.
        if (options.up.empty()) throw UsageError("the camera's up is zero, not finite or parallel to its view direction");
        throw UsageError({Field::Up, ": must be non-zero and not parallel to the view direction"});
    }
}

void placeCamera(const RenderOptions& options, const scene::Scene& scene, scene::Pose& pose) {
    const bool modelFile = import::isModelFile(options.scene);
    scene::Camera& camera = pose.camera;
    // One traversal serves every use below: a large model's vertices are many.
    const std::optional<scene::BoundingSphere> bounds = camera.fit || options.fit || modelFile || options.gltfCamera
                                                             ? scene::drawnBounds(scene, pose.parameters)
                                                             : std::nullopt;
    const float aspect = float(options.width) / float(options.height);
    if (options.gltfCamera) {
        camera = gltfCamera(scene, pose, *options.gltfCamera, bounds.value_or(scene::BoundingSphere{}));
    } else if (camera.fit && bounds) {
        camera = scene::fitCamera(camera, *bounds, aspect);
    }
    applyCameraOptions(options, camera);
    if (!bounds) return;  // nothing drawn: nothing to frame
    if (options.fit) {
        camera = scene::fitCamera(camera, *bounds, aspect);
    } else if (modelFile) {
        scene::encloseSphere(camera, *bounds);
    }
}

}  // namespace vkphong::capture
