#include "gltf/gltf_animation.h"

#include "import/imported_model.h"

#include <cmath>

namespace vkphong::import {
namespace {

constexpr const char* kPathNames[] = {"translation", "rotation", "scale"};
constexpr const char* kComponents = "xyzw";

[[noreturn]] void fail(const std::string& file, const std::string& where, const std::string& what) {
    throw ImportError(file + ": " + where + ": " + what);
}

int pathOf(const std::string& name) {
    for (int p = 0; p < 3; ++p)
        if (name == kPathNames[p]) return p;
    return -1;
}

scene::Value parameterValue(std::uint32_t index) { return scene::Value{0.0f, index, false}; }
scene::Value literal(double x) { return scene::Value{static_cast<float>(x), std::nullopt, false}; }

scene::Channel::Interpolation interpolationOf(const std::string& name, const std::string& file, const std::string& where) {
    if (name.empty() || name == "LINEAR") return scene::Channel::Interpolation::Linear;
    if (name == "STEP") return scene::Channel::Interpolation::Step;
    if (name == "CUBICSPLINE") return scene::Channel::Interpolation::CubicSpline;
    fail(file, where + ".interpolation", "expected LINEAR, STEP or CUBICSPLINE, got \"" + name + "\"");
}

}  // namespace

GltfAnimations::GltfAnimations(const tinygltf::Model& model, const AccessorReader& reader, std::string file)
    : model_(model), reader_(reader), file_(std::move(file)) {
    for (const tinygltf::Animation& a : model_.animations) {
        for (const tinygltf::AnimationChannel& c : a.channels) {
            const int path = pathOf(c.target_path);
            if (c.target_path == "weights") ++weightChannels_;
            else if (path < 0 || c.target_node < 0) ++otherChannels_;
            else animated_[std::size_t(c.target_node)][std::size_t(path)] = true;  // checked in channel()
        }
    }
}

scene::Transform GltfAnimations::edge(const tinygltf::Node& n, std::size_t index, std::vector<scene::Parameter>& parameters) {
    const std::string where = "nodes[" + std::to_string(index) + "]";
    if (n.matrix.size() == 16) fail(file_, where, "an animated node must not have a matrix (glTF 2.0, 3.5.3), only translation, rotation and scale");
    const std::array<bool, kPaths>& animated = animated_.at(index);
    // The node's own values, or glTF's defaults where it gives none.
    const std::array<std::vector<double>, kPaths> rest{
        n.translation.size() == 3 ? n.translation : std::vector<double>{0, 0, 0},
        n.rotation.size() == 4 ? n.rotation : std::vector<double>{0, 0, 0, 1},
        n.scale.size() == 3 ? n.scale : std::vector<double>{1, 1, 1}};
    std::array<std::array<scene::Value, 4>, kPaths> values;
    for (int p = 0; p < kPaths; ++p) {
        const auto width = rest[std::size_t(p)].size();
        if (animated[std::size_t(p)]) firstParameter_[{index, p}] = static_cast<std::uint32_t>(parameters.size());
        for (std::size_t j = 0; j < width; ++j) {
            const double v = rest[std::size_t(p)][j];
            if (!animated[std::size_t(p)]) {
                values[std::size_t(p)][j] = literal(v);
                continue;
            }
            values[std::size_t(p)][j] = parameterValue(static_cast<std::uint32_t>(parameters.size()));
            parameters.push_back({where + "." + kPathNames[p] + "." + kComponents[j], static_cast<float>(v), {}, {}, true});
        }
    }
    using Kind = scene::TransformOp::Kind;
    scene::TransformOp t{Kind::Translate, {values[0][0], values[0][1], values[0][2]}, {}, {}};
    scene::TransformOp r{Kind::Quaternion, {values[1][0], values[1][1], values[1][2]}, values[1][3], {}};
    scene::TransformOp s{Kind::Scale, {values[2][0], values[2][1], values[2][2]}, {}, {}};
    return {t, r, s};
}

std::vector<float> GltfAnimations::times(int accessor, const std::string& where) const {
    if (accessor < 0 || std::size_t(accessor) >= model_.accessors.size()) fail(file_, where, "no accessor " + std::to_string(accessor));
    std::vector<float> t = reader_.keyframes(accessor, 1, where);
    if (t.empty()) fail(file_, where, "an animation sampler needs at least one key");
    for (std::size_t k = 1; k < t.size(); ++k) {
        if (!(t[k] > t[k - 1])) {
            fail(file_, where, "key times must increase: key " + std::to_string(k) + " (" + std::to_string(t[k]) +
                                   " s) is not after key " + std::to_string(k - 1) + " (" + std::to_string(t[k - 1]) + " s)");
        }
    }
    if (t.front() < 0.0f) fail(file_, where, "key times must not be negative, got " + std::to_string(t.front()));
    return t;
}

scene::Channel GltfAnimations::channel(const tinygltf::Animation& a, const tinygltf::AnimationChannel& c,
                                       const std::string& where) const {
    if (c.sampler < 0 || std::size_t(c.sampler) >= a.samplers.size()) {
        fail(file_, where + ".sampler", "no sampler " + std::to_string(c.sampler) + " in this animation (" +
                                            std::to_string(a.samplers.size()) + ")");
    }
    const int path = pathOf(c.target_path);
    const tinygltf::AnimationSampler& s = a.samplers[std::size_t(c.sampler)];
    const std::string at = where.substr(0, where.find(".channels")) + ".samplers[" + std::to_string(c.sampler) + "]";
    scene::Channel out;
    out.target = "nodes[" + std::to_string(c.target_node) + "]." + c.target_path;
    out.parameter = firstParameter_.at({std::size_t(c.target_node), path});
    out.rotation = path == kRotation;
    out.width = out.rotation ? 4 : 3;
    out.interpolation = interpolationOf(s.interpolation, file_, at);
    out.times = times(s.input, at + ".input");
    if (s.output < 0 || std::size_t(s.output) >= model_.accessors.size()) fail(file_, at + ".output", "no accessor " + std::to_string(s.output));
    out.values = reader_.keyframes(s.output, int(out.width), at + ".output");
    const std::size_t perKey = out.width * (out.interpolation == scene::Channel::Interpolation::CubicSpline ? 3 : 1);
    if (out.values.size() != out.times.size() * perKey) {
        fail(file_, at + ".output", std::to_string(out.values.size() / out.width) + " values for " +
                                        std::to_string(out.times.size()) + " keys (" + s.interpolation +
                                        " needs " + std::to_string(perKey / out.width) + " per key)");
    }
    return out;
}

std::vector<scene::Animation> GltfAnimations::read() const {
    std::vector<scene::Animation> out;
    for (std::size_t i = 0; i < model_.animations.size(); ++i) {
        const tinygltf::Animation& a = model_.animations[i];
        scene::Animation animation;
        animation.name = a.name.empty() ? "animations[" + std::to_string(i) + "]" : a.name;
        animation.loop = true;
        for (std::size_t k = 0; k < a.channels.size(); ++k) {
            const tinygltf::AnimationChannel& c = a.channels[k];
            const std::string where = "animations[" + std::to_string(i) + "].channels[" + std::to_string(k) + "]";
            const int path = pathOf(c.target_path);
            if (path < 0 || c.target_node < 0) continue;  // counted in the constructor
            if (std::size_t(c.target_node) >= model_.nodes.size()) {
                fail(file_, where + ".target.node", "no node " + std::to_string(c.target_node));
            }
            if (!firstParameter_.count({std::size_t(c.target_node), path})) continue;  // not in the drawn scene
            animation.channels.push_back(channel(a, c, where));
            animation.duration = std::max(animation.duration, animation.channels.back().times.back());
        }
        out.push_back(std::move(animation));
    }
    return out;
}

std::vector<std::string> GltfAnimations::warnings() const {
    std::vector<std::string> out;
    const auto plural = [](std::size_t n) { return std::to_string(n) + (n == 1 ? " animation channel" : " animation channels"); };
    if (weightChannels_) out.push_back(file_ + ": " + plural(weightChannels_) + " on morph target weights: ignored (the base mesh is drawn)");
    if (otherChannels_) out.push_back(file_ + ": " + plural(otherChannels_) + " without a node's translation, rotation or scale as target: ignored");
    return out;
}

}  // namespace vkphong::import
