#include "camera_reader.h"

#include "scene/camera_fit.h"
#include "scene/model_camera.h"

#include <cmath>
#include <stdexcept>

namespace vkphong::scenefile {
namespace {

void checkFovy(const Reader& r, float fovy) {
    if (!(fovy > 0.0f && fovy < 180.0f)) r.at("fovy").fail("fovy must be in (0, 180) degrees");
}

scene::Camera::Projection projectionOf(const Reader& r) {
    const std::optional<Reader> p = r.find("projection");
    if (!p) return scene::Camera::Projection::Perspective;
    const std::string name = p->string();
    if (name == "perspective") return scene::Camera::Projection::Perspective;
    if (name == "orthographic") return scene::Camera::Projection::Orthographic;
    p->fail("unknown projection " + import::inQuotes(name) + " (expected perspective or orthographic)");
}

// "projection" and the one field that sizes the view: fovy for a perspective camera,
// height for an orthographic one (required unless the fit chooses it). The other is
// refused rather than ignored, so a file never says something the image does not show.
void readProjection(const Reader& r, scene::Camera& c, bool fitted) {
    c.projection = projectionOf(r);
    if (c.projection == scene::Camera::Projection::Perspective) {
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
scene::BoundingSphere boundsOf(const Reader& r, const scene::Scene& scene) {
    try {
        return scene::drawnBounds(scene, scene.parameterValues()).value_or(scene::BoundingSphere{});
    } catch (const std::invalid_argument& e) {  // a rotation axis the parameters make zero
        r.fail(e.what());
    }
}

scene::Camera readFitCamera(const Reader& r, const scene::Scene& scene) {
    r.fields({"fit", "direction", "up", "fovy", "projection", "height"});
    scene::Camera c;
    const glm::vec3 direction = r.find("direction") ? r.at("direction").vec3() : scene::kDefaultFitDirection;
    if (!(glm::length(direction) > 0.0f)) r.at("direction").fail("direction must not be zero");
    if (auto u = r.find("up")) c.up = u->vec3();
    readProjection(r, c, true);
    if (!upIsUsable(direction, c.up)) {
        r.find("up").value_or(r).fail("up must be non-zero and not parallel to the direction");
    }
    c.eye = direction;  // the eye lies along `direction` from the centre, looking back
    c.center = glm::vec3(0.0f);
    c.fit = true;
    return scene::fitCamera(c, boundsOf(r, scene), 1.0f);
}

scene::Camera readGltfCamera(const Reader& r, const scene::Scene& scene) {
    r.fields({"gltf"});
    const Reader index = r.at("gltf");
    const float n = index.number();
    if (!(n >= 0.0f && n == std::floor(n))) index.fail("expected a camera index (a non-negative integer)");
    try {
        return scene::modelCamera(scene, static_cast<std::size_t>(n), scene.parameterValues(), boundsOf(r, scene));
    } catch (const std::invalid_argument& e) {
        index.fail(e.what());
    }
}

}  // namespace

bool placedAfterTree(const Reader& r) {
    if (r.json().is_object() && r.find("gltf")) return true;
    const std::optional<Reader> fit = r.json().is_object() ? r.find("fit") : std::nullopt;
    return fit && fit->boolean();
}

scene::Camera readLookAtCamera(const Reader& r) {
    r.fields({"eye", "center", "up", "fovy", "near", "far", "fit", "projection", "height"});
    scene::Camera c;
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

scene::Camera readPlacedCamera(const Reader& r, const scene::Scene& scene) {
    return r.find("gltf") ? readGltfCamera(r, scene) : readFitCamera(r, scene);
}

}  // namespace vkphong::scenefile
