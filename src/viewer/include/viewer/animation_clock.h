// The viewer's animation clock (docs/scene_format.md, "Animation"): Space plays and pauses,
// the panel's time slider scrubs, and while it plays each tracked parameter follows its
// track, unless a slider or key moved it since, which keeps the user's value (the
// sliders still override) until the time is scrubbed.
#pragma once

#include "viewer/controls.h"
#include "scene/scene.h"

#include <optional>
#include <vector>

namespace vkphong::viewer {

class AnimationClock {
public:
    explicit AnimationClock(float time = 0.0f) : time_(time) {}

    // Playing: the clock moves on by `seconds` (shaders read it as frame.time) and the
    // tracked parameters not held by the user take their tracks' values at the new
    // time. Paused: nothing changes.
    void advance(float seconds, const scene::Scene& scene, viewer::Controls& controls);
    // The panel's slider: every tracked parameter takes its value at `time`, held or not.
    void scrub(float time, const scene::Scene& scene, viewer::Controls& controls);

    void togglePlaying() { playing_ = !playing_; }
    bool playing() const { return playing_; }
    float time() const { return time_; }

private:
    // Sets the tracked parameters at time_; `all` includes the ones the user moved.
    void apply(const scene::Scene& scene, viewer::Controls& controls, bool all);

    float time_;
    bool playing_ = false;
    std::vector<std::optional<float>> lastSet_;  // by parameter: the value the clock last gave it
};

}  // namespace vkphong::viewer
