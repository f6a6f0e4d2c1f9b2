#include "scene/scene.h"

namespace vkphong::scene {

std::vector<float> Scene::parameterValues() const {
    std::vector<float> values;
    values.reserve(parameters.size());
    for (const Parameter& p : parameters) values.push_back(p.value);
    return values;
}

}  // namespace vkphong::scene
