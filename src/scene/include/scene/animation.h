// Animation tracks evaluated on a clock (docs/scene_format.md, "Animation"): each track gives
// its parameter a value at time t, clamped to the parameter's min/max.
#pragma once

#include "scene/scene.h"

#include <span>
#include <vector>

namespace vkphong::scene {

// The track's value at `t` seconds, before clamping: before the first key the first
// value, after the last the last (`t` already wrapped for a looping animation).
//   step:   the value of the last key at or before t
//   linear: straight between the two keys around t
//   cubic:  Catmull-Rom: the Hermite curve through the two keys around t with tangents
//           (v[i+1] - v[i-1]) / (t[i+1] - t[i-1]), one-sided at the first and last key
float trackValue(const Track& track, float t);

// A glTF channel's `width` values at `t` seconds (glTF 2.0, "Animations" and Appendix C):
// before the first key the first value, after the last the last.
//   step:        the value of the last key at or before t
//   linear:      straight between the two keys around t; a rotation: slerp on the
//                shorter arc (the second key negated when their dot product is below 0)
//   cubicspline: (2s^3 - 3s^2 + 1) v_k + (s^3 - 2s^2 + s) h b_k + (-2s^3 + 3s^2) v_k+1
//                + (s^3 - s^2) h a_k+1, h = t_k+1 - t_k, s = (t - t_k) / h, with b_k the
//                out-tangent of key k and a_k+1 the in-tangent of the next
// A rotation's result is normalised.
std::vector<float> channelValue(const Channel& channel, float t);

// `t` as the animation's tracks see it: wrapped into [0, duration) when it loops.
float animationTime(const Animation& animation, float t);

// Sets every tracked parameter's value (Parameter::value) to its track's value at `t`,
// clamped to its min/max. A scene without animation is left alone. (A frame leaves the
// scene as loaded and animates a Pose: pose.h.)
void applyAnimation(Scene& scene, float t);

// Whether parameter `index` is driven by a track or a channel.
bool isAnimated(const Scene& scene, std::size_t index);

}  // namespace vkphong::scene
