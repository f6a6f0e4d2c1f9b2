// The scene's parameters as the viewer edits them: current values, changed by the same
// clamped call from sliders and from keys, and kept by name across a scene reload.
#pragma once

#include "scene/pose.h"
#include "scene/scene.h"

#include <cstddef>
#include <vector>

namespace vkphong::viewer {

class Controls {
public:
    explicit Controls(const scene::Scene& scene) : Controls(scene, scene::filePose(scene)) {}
    // Starting from `pose`'s values (the command's --set and --time), not the file's.
    Controls(const scene::Scene& scene, const scene::Pose& pose) { adoptScene(scene, pose); }

    // Sliders and keys both go through this: clamped to the parameter's min/max where
    // it has them (Parameter::clamped). An index out of range or a non-finite value is ignored.
    void setParameter(std::size_t index, float value);
    const std::vector<float>& parameterValues() const { return values_; }  // the frame's Pose::parameters
    const std::vector<scene::Parameter>& parameters() const { return parameters_; }  // names, ranges

    // The amount one arrow key press adds: (max - min) / 100 with both bounds; otherwise
    // 1 when the scene's value has magnitude >= 10 (an angle in degrees), else 0.1.
    float step(std::size_t index) const;

    // After a scene reload: parameters that still exist by name keep their values
    // (clamped to the new ranges), new ones take the value `pose` gives them (the file's
    // without one).
    void adoptScene(const scene::Scene& scene) { adoptScene(scene, scene::filePose(scene)); }
    void adoptScene(const scene::Scene& scene, const scene::Pose& pose);

private:
    std::vector<scene::Parameter> parameters_;  // as in the scene, value the starting pose's (step() reads it)
    std::vector<float> values_;          // current values, parameters_ order
};

}  // namespace vkphong::viewer
