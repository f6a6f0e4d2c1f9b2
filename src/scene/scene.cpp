#include "scene/scene.h"

#include <algorithm>

namespace vkphong::scene {

const char* lightTypeName(Light::Type type) {
    switch (type) {
    case Light::Type::Directional: return "directional";
    case Light::Type::Point: return "point";
    case Light::Type::Spot: return "spot";
    }
    return "light";
}

float Parameter::clamped(float v) const {
    if (min) v = std::max(v, *min);
    if (max) v = std::min(v, *max);
    return v;
}

std::vector<float> Scene::parameterValues() const {
    std::vector<float> values;
    values.reserve(parameters.size());
    for (const Parameter& p : parameters) values.push_back(p.value);
    return values;
}

}  // namespace vkphong::scene
