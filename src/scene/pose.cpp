#include "scene/pose.h"

#include "scene/animation.h"

namespace vkphong::scene {

Pose filePose(const Scene& scene) { return {scene.parameterValues(), 0.0f, scene.camera}; }

void applyAnimation(const Scene& scene, float t, Pose& pose) {
    pose.time = t;
    if (!scene.animation) return;
    const float at = animationTime(*scene.animation, t);
    for (const Track& track : scene.animation->tracks)
        pose.parameters.at(track.parameter) = scene.parameters.at(track.parameter).clamped(trackValue(track, at));
    for (const Channel& channel : scene.animation->channels) {
        const std::vector<float> v = channelValue(channel, at);
        for (std::uint32_t j = 0; j < channel.width; ++j) pose.parameters.at(channel.parameter + j) = v[j];
    }
}

std::vector<Parameter> posedParameters(const Scene& scene, const Pose& pose) {
    std::vector<Parameter> parameters = scene.parameters;
    for (std::size_t i = 0; i < parameters.size(); ++i) parameters[i].value = pose.parameters.at(i);
    return parameters;
}

}  // namespace vkphong::scene
