// The scene's parameters as the viewer edits them: current values, changed by the same
// clamped call from sliders and from keys, and kept by name across a scene reload.
#pragma once

#include "scene/scene.h"

#include <cstddef>
#include <vector>

namespace vkphong::scene {

class Controls {
public:
    explicit Controls(const Scene& scene) { adoptScene(scene); }

    // Sliders and keys both go through this: clamped to the parameter's min/max where
    // it has them. An index out of range or a non-finite value is ignored.
    void setParameter(std::size_t index, float value);
    const std::vector<float>& parameterValues() const { return values_; }  // what traverse() takes
    const std::vector<Parameter>& parameters() const { return parameters_; }  // names, ranges

    // The amount one arrow key press adds: (max - min) / 100 with both bounds; otherwise
    // 1 when the scene's value has magnitude >= 10 (an angle in degrees), else 0.1.
    float step(std::size_t index) const;

    // After a scene reload: parameters that still exist by name keep their values
    // (clamped to the new ranges), new ones take the scene's value.
    void adoptScene(const Scene& scene);

private:
    std::vector<Parameter> parameters_;  // as in the scene: value is the scene's value
    std::vector<float> values_;          // current values, parameters_ order
};

}  // namespace vkphong::scene
