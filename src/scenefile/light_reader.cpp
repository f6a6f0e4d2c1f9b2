#include "light_reader.h"

#include <algorithm>
#include <cmath>

namespace vkphong::scenefile {
namespace {

// A unit vector along the non-zero vector at `r`.
glm::vec3 unitVector(const Reader& r) {
    const glm::vec3 d = r.vec3();
    const float largest = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
    if (largest == 0.0f) r.fail("direction must not be zero");
    return glm::normalize(d / largest);  // divided first: no overflow in the length
}

glm::vec3 readAttenuation(const Reader& r) {
    glm::vec3 k{};
    const std::vector<Reader> items = r.items(3, "numbers (k0, k1, k2)");
    for (int i = 0; i < 3; ++i) {
        k[i] = items[std::size_t(i)].number();
        if (k[i] < 0.0f) items[std::size_t(i)].fail("attenuation must not be negative, got " + items[std::size_t(i)].json().dump());
    }
    if (k == glm::vec3(0.0f)) r.fail("attenuation must not be all zero (att = 1 / (k0 + k1 d + k2 d^2))");
    return k;
}

void readSpot(const Reader& r, scene::Light& light) {
    light.direction = unitVector(r.at("direction"));
    const Reader cutoff = r.at("cutoff");
    light.cutoff = cutoff.number();
    if (!(light.cutoff >= 0.0f && light.cutoff <= 90.0f) && light.cutoff != scene::kNoCone) {
        cutoff.fail("cutoff must be in [0, 90] degrees, or 180 for no cone, got " + cutoff.json().dump());
    }
    if (auto e = r.find("exponent")) {
        light.exponent = e->number();
        if (light.exponent < 0.0f || light.exponent > 128.0f) e->fail("exponent must be in [0, 128], got " + e->json().dump());
    }
}

scene::Light::Type typeOf(const Reader& type) {
    using T = scene::Light::Type;
    return type.choice<T>("light type", {{"directional", T::Directional}, {"point", T::Point}, {"spot", T::Spot}});
}

}  // namespace

glm::vec3 readIntensity(const Reader& r) {
    for (const Reader& c : r.items(3, "numbers")) {
        if (c.number() < 0.0f) c.fail("intensity must not be negative, got " + c.json().dump());
    }
    return r.vec3();
}

scene::Light readLight(const Reader& r) {
    scene::Light light;
    light.type = typeOf(r.at("type"));
    switch (light.type) {
    case scene::Light::Type::Directional:
        r.fields({"type", "to_light", "intensity"});
        light.toLight = unitVector(r.at("to_light"));
        break;
    case scene::Light::Type::Point:
        r.fields({"type", "position", "intensity", "attenuation"});
        break;
    case scene::Light::Type::Spot:
        r.fields({"type", "position", "direction", "cutoff", "exponent", "intensity", "attenuation"});
        readSpot(r, light);
        break;
    }
    if (light.type != scene::Light::Type::Directional) {
        light.position = r.at("position").vec3();
        if (auto a = r.find("attenuation")) light.attenuation = readAttenuation(*a);
    }
    if (auto i = r.find("intensity")) light.intensity = readIntensity(*i);
    return light;
}

}  // namespace vkphong::scenefile
