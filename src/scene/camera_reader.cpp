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

Camera::Projection projectionOf(const Reader& r) {
    const std::optional<Reader> p = r.find("projection");
    if (!p) return Camera::Projection::Perspective;
    const std::string name = p->string();
    if (name == "perspective") return Camera::Projection::Perspective;
    if (name == "orthographic") return Camera::Projection::Orthographic;
    p->fail("unknown projection " + inQuotes(name) + " (expected perspective or orthographic)");
}

// "projection" and the one field that sizes the view: fovy for a perspective camera,
// height for an orthographic one (required unless the fit chooses it). The other is
// refused rather than ignored, so a file never says something the image does not show.
void readProjection(const Reader& r, Camera& c, bool fitted) {
    c.projection = projectionOf(r);
    if (c.projection == Camera::Projection::Perspective) {
        if (auto h = r.find("height"))
            h->fail(R"(height is for orthographic cameras ("projection": "orthographic"))");
        if (auto f = r.find("fovy")) c.fovy = f->number();
        checkFovy(r, c.fovy);
        return;
    }
    if (auto f = r.find("fovy")) f->fail("fovy is for perspective cameras; an orthographic one is sized by its height");
    if (fitted) {
        if (auto h = r.find("height")) h->fail("height is chosen by the fit");
        return;
    }
    const Reader height = r.at("height");
    c.height = height.number();
    if (!(c.height > 0.0f)) height.fail("height must be greater than 0");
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
    r.fields({"fit", "direction", "up", "fovy", "projection", "height"});
    Camera c;
    const glm::vec3 direction = r.find("direction") ? r.at("direction").vec3() : kDefaultFitDirection;
    if (!(glm::length(direction) > 0.0f)) r.at("direction").fail("direction must not be zero");
    if (auto u = r.find("up")) c.up = u->vec3();
    readProjection(r, c, true);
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
    if (camera->orthographic) {
        c.projection = Camera::Projection::Orthographic;
        c.height = camera->height;
    }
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
    r.fields({"eye", "center", "up", "fovy", "near", "far", "fit", "projection", "height"});
    Camera c;
    c.eye = r.at("eye").vec3();
    c.center = r.at("center").vec3();
    c.up = r.at("up").vec3();
    if (auto f = r.find("near")) c.near = f->number();
    if (auto f = r.find("far")) c.far = f->number();

    readProjection(r, c, false);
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
