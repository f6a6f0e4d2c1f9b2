#include "animation_reader.h"

namespace vkphong::scenefile {
namespace {

scene::Track::Interpolation interpolationOf(const Reader& r) {
    using I = scene::Track::Interpolation;
    return r.choice<I>("interpolation", {{"step", I::Step}, {"linear", I::Linear}, {"cubic", I::Cubic}});
}

std::uint32_t parameterIndex(const Reader& r, const std::string& name, const std::vector<scene::Parameter>& parameters) {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < parameters.size(); ++i) {
        if (parameters[i].name == name) return static_cast<std::uint32_t>(i);
        names.push_back(parameters[i].name);
    }
    r.fail("unknown parameter " + import::inQuotes(name) + " (parameters: " + (names.empty() ? "none" : joined(names)) + ")");
}

std::vector<glm::vec2> readKeys(const Reader& r) {
    const std::vector<Reader> items = r.items();
    if (items.empty()) r.fail("a track needs at least one key [time, value]");
    std::vector<glm::vec2> keys;
    for (const Reader& item : items) {
        const std::vector<Reader> pair = item.items(2, "numbers [time, value]");
        const glm::vec2 key{pair[0].number(), pair[1].number()};
        if (!keys.empty() && !(key.x > keys.back().x)) {
            pair[0].fail("key times must increase: " + shortest(key.x) + " after " + shortest(keys.back().x));
        }
        keys.push_back(key);
    }
    return keys;
}

}  // namespace

scene::Animation readAnimation(const Reader& r, const std::vector<scene::Parameter>& parameters) {
    r.fields({"duration", "loop", "tracks"});
    scene::Animation animation;
    if (auto l = r.find("loop")) animation.loop = l->boolean();
    float lastKey = 0.0f;
    const Reader tracks = r.at("tracks");
    for (const auto& [name, spec] : tracks.members()) {
        spec.fields({"interpolation", "keys"});
        scene::Track track;
        track.parameter = parameterIndex(spec, name, parameters);
        if (auto i = spec.find("interpolation")) track.interpolation = interpolationOf(*i);
        track.keys = readKeys(spec.at("keys"));
        lastKey = std::max(lastKey, track.keys.back().x);
        animation.tracks.push_back(std::move(track));
    }
    animation.duration = lastKey;
    if (auto d = r.find("duration")) {
        animation.duration = d->number();
        if (!(animation.duration > 0.0f)) d->fail("duration must be greater than 0, got " + d->json().dump());
    } else if (animation.loop && !(animation.duration > 0.0f)) {
        r.fail("a looping animation needs a duration greater than 0 (or keys after time 0)");
    }
    return animation;
}

}  // namespace vkphong::scenefile
