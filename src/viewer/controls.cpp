#include "viewer/controls.h"

#include <algorithm>
#include <cmath>

namespace vkphong::viewer {

void Controls::setParameter(std::size_t index, float value) {
    if (index >= values_.size() || !std::isfinite(value)) return;
    values_[index] = parameters_[index].clamped(value);
}

float Controls::step(std::size_t index) const {
    if (index >= parameters_.size()) return 0.0f;
    const scene::Parameter& p = parameters_[index];
    if (p.min && p.max) return (*p.max - *p.min) / 100.0f;
    return std::abs(p.value) >= 10.0f ? 1.0f : 0.1f;
}

void Controls::adoptScene(const scene::Scene& scene, const scene::Pose& pose) {
    std::vector<scene::Parameter> parameters = scene::posedParameters(scene, pose);
    std::vector<float> values;
    for (const scene::Parameter& p : parameters) {
        const auto old = std::find_if(parameters_.begin(), parameters_.end(),
                                      [&](const scene::Parameter& q) { return q.name == p.name; });
        values.push_back(p.clamped(old != parameters_.end() ? values_[std::size_t(old - parameters_.begin())] : p.value));
    }
    parameters_ = std::move(parameters);
    values_ = std::move(values);
}

}  // namespace vkphong::viewer
