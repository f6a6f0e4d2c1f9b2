#include "viewer/animation_clock.h"

#include "scene/animation.h"

namespace vkphong::viewer {

void AnimationClock::advance(float seconds, const scene::Scene& scene, viewer::Controls& controls) {
    if (!playing_) return;
    time_ += seconds;  // frame.time runs with or without an animation to follow it
    apply(scene, controls, false);
}

void AnimationClock::scrub(float time, const scene::Scene& scene, viewer::Controls& controls) {
    time_ = time;
    apply(scene, controls, true);
}

void AnimationClock::apply(const scene::Scene& scene, viewer::Controls& controls, bool all) {
    if (!scene.animation) return;
    lastSet_.resize(controls.parameterValues().size());
    const float t = scene::animationTime(*scene.animation, time_);
    for (const scene::Track& track : scene.animation->tracks) {
        const std::size_t i = track.parameter;
        if (i >= lastSet_.size()) continue;  // a reload in between: the next apply has the new sizes
        // Moved by a slider or key since the clock set it: the user's value stays.
        const bool held = lastSet_[i] && *lastSet_[i] != controls.parameterValues()[i];
        if (held && !all) continue;
        controls.setParameter(i, scene::trackValue(track, t));  // clamped to min/max there
        lastSet_[i] = controls.parameterValues()[i];
    }
}

}  // namespace vkphong::viewer
