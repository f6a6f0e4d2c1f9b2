#include "camera_reader.h"

#include "camera_fit.h"
#include "traverse.h"

#include <cmath>
#include <stdexcept>

namespace vkphong::scene {
namespace {

void checkFovy(const Reader& r, float fovy) {
    if (!(fovy > 0.0f && fovy < 180.0f)) r.at("fovy").fail("fovy must be in (0, 180) degrees");
}

// Whether `up` is usable with the view direction `forward`.
bool upIsUsable(glm::vec3 forward, glm::vec3 up) {
    return glm::length(glm::cross(glm::normalize(forward), up)) > 1e-6f * glm::length(up);
}

// The bounds the camera frames; a unit sphere at the origin when nothing is drawn.
BoundingSphere boundsOf(const Reader& r, const Scene& scene) {
    try {
        return drawnBounds(scene, scene.parameterValues()).value_or(BoundingSphere{});
    } catch (const std::invalid_argument& e) {  // a rotation axis the parameters make zero
        r.fail(e.what());
    }
}

Camera readFitCamera(const Reader& r, const Scene& scene) {
    r.fields({"fit", "direction", "up", "fovy"});
    Camera c;
    const glm::vec3 direction = r.find("direction") ? r.at("direction").vec3() : kDefaultFitDirection;
    if (!(glm::length(direction) > 0.0f)) r.at("direction").fail("direction must not be zero");
    if (auto u = r.find("up")) c.up = u->vec3();
    if (auto f = r.find("fovy")) c.fovy = f->number();
    checkFovy(r, c.fovy);
    if (!upIsUsable(direction, c.up)) {
        r.find("up").value_or(r).fail("up must be non-zero and not parallel to the direction");
    }
    c.eye = direction;  // the eye lies along `direction` from the centre, looking back
    c.center = glm::vec3(0.0f);
    c.fit = true;
    return fitCamera(c, boundsOf(r, scene), 1.0f);
}

Camera readGltfCamera(const Reader& r, const Scene& scene, const std::optional<ModelImports::First>& first) {
    r.fields({"gltf"});
    const Reader index = r.at("gltf");
    const float n = index.number();
    if (!(n >= 0.0f && n == std::floor(n))) index.fail("expected a camera index (a non-negative integer)");
    if (!first) index.fail("no model is imported, so there is no glTF camera");
    const auto i = static_cast<std::size_t>(n);
    if (i >= first->cameras.size()) {
        index.fail("camera " + std::to_string(i) + " out of range (the first imported model has " +
                   std::to_string(first->cameras.size()) + " cameras)");
    }
    const std::optional<ImportedCamera>& camera = first->cameras[i];
    if (!camera) index.fail("camera " + std::to_string(i) + " is on no node of the model's scene");
    if (camera->orthographic) index.fail("camera " + std::to_string(i) + " is orthographic, which vkphong does not support");
    std::vector<std::size_t> path = first->treePath;
    path.insert(path.end(), camera->nodePath.begin(), camera->nodePath.end());
    const glm::mat4 world = nodeMatrix(scene.root, path, scene.parameterValues());
    // A glTF camera looks down its node's -z with +y up.
    Camera c;
    c.eye = glm::vec3(world * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    const glm::vec3 forward = glm::normalize(glm::mat3(world) * glm::vec3(0.0f, 0.0f, -1.0f));
    c.up = glm::normalize(glm::mat3(world) * glm::vec3(0.0f, 1.0f, 0.0f));
    const BoundingSphere bounds = boundsOf(r, scene);
    // The centre (where the viewer orbits) at the depth of what is drawn.
    c.center = c.eye + forward * std::max(glm::dot(bounds.center - c.eye, forward), camera->near);
    c.fovy = camera->fovy;
    if (camera->far) {
        c.near = camera->near;
        c.far = *camera->far;
    } else {  // an infinite glTF far plane: enclose what is drawn instead
        encloseSphere(c, bounds);
        c.near = camera->near;
        c.far = std::max(c.far, 2.0f * c.near);
    }
    return c;
}

}  // namespace

bool placedAfterTree(const Reader& r) {
    if (r.json().is_object() && r.find("gltf")) return true;
    const std::optional<Reader> fit = r.json().is_object() ? r.find("fit") : std::nullopt;
    return fit && fit->boolean();
}

Camera readLookAtCamera(const Reader& r) {
    r.fields({"eye", "center", "up", "fovy", "near", "far", "fit"});
    Camera c;
    c.eye = r.at("eye").vec3();
    c.center = r.at("center").vec3();
    c.up = r.at("up").vec3();
    if (auto f = r.find("fovy")) c.fovy = f->number();
    if (auto f = r.find("near")) c.near = f->number();
    if (auto f = r.find("far")) c.far = f->number();

    checkFovy(r, c.fovy);
    if (!(c.near > 0.0f)) r.at("near").fail("near must be greater than 0");
    if (!(c.far > c.near)) {
        r.find("far").value_or(r).fail("far (" + shortest(c.far) + ") must be greater than near (" + shortest(c.near) +
                                       ")");
    }
    if (c.center == c.eye) r.at("center").fail("center must differ from eye");
    if (!upIsUsable(c.center - c.eye, c.up)) r.at("up").fail("up must be non-zero and not parallel to the view direction");
    return c;
}

Camera readPlacedCamera(const Reader& r, const Scene& scene, const std::optional<ModelImports::First>& firstImport) {
    return r.find("gltf") ? readGltfCamera(r, scene, firstImport) : readFitCamera(r, scene);
}

}  // namespace vkphong::scene
