#include "scene/model_animation.h"

#include <algorithm>
#include <stdexcept>

namespace vkphong::scene {
namespace {

// Removes from `channels` those on the parameters `played` drives.
void removeChannelsOf(const Animation& played, std::vector<Channel>& channels) {
    std::erase_if(channels, [&](const Channel& c) {
        return std::any_of(played.channels.begin(), played.channels.end(),
                           [&](const Channel& p) { return p.parameter == c.parameter; });
    });
}

}  // namespace

std::string modelAnimationList(const Scene& scene) {
    std::string out;
    for (std::size_t i = 0; i < scene.modelAnimations.size(); ++i) {
        out += (i ? ", " : "") + std::to_string(i) + " \"" + scene.modelAnimations[i].name + "\"";
    }
    return out;
}

void selectModelAnimation(Scene& scene, std::size_t index) {
    const std::size_t n = scene.modelAnimations.size();
    if (n == 0) throw std::out_of_range("the scene has no glTF animations");
    if (index >= n) {
        throw std::out_of_range("the model has " + std::to_string(n) + (n == 1 ? " animation (" : " animations (") +
                                modelAnimationList(scene) + ")");
    }
    const Animation& chosen = scene.modelAnimations[index];
    if (!scene.animation) {
        scene.animation = chosen;
    } else {
        Animation& a = *scene.animation;
        if (scene.modelAnimation) removeChannelsOf(scene.modelAnimations[*scene.modelAnimation], a.channels);
        a.channels.insert(a.channels.end(), chosen.channels.begin(), chosen.channels.end());
        if (a.tracks.empty()) {
            a.duration = chosen.duration;
            a.loop = chosen.loop;
        }
        a.name = chosen.name;
    }
    scene.modelAnimation = index;
}

}  // namespace vkphong::scene
