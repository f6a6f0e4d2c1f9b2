#include "capture/field_text.h"

#include <array>

namespace vkphong::capture {
namespace {

std::function<std::string(Field)>& shower() {
    static std::function<std::string(Field)> show = fieldName;
    return show;
}

}  // namespace

std::string fieldName(Field field) {
    static constexpr std::array kNames{"width",  "height", "assignments", "time",     "shading", "interpolation",
                                       "term",   "device", "samples",     "gltfCamera", "eye",   "center",
                                       "up",     "fovy",   "ortho",       "output",   "frames",  "fps",
                                       "sweeps", "params", "shard",       "shardCount", "manifest", "progress",
                                       "uniforms", "textures", "pixel", "animation", "color",
                                       "outputDepth", "outputIds"};
    static_assert(kNames.size() == std::size_t(Field::OutputIds) + 1, "a name for each field");
    return kNames[std::size_t(field)];
}

void showFieldsAs(std::function<std::string(Field)> show) { shower() = std::move(show); }

std::string shownField(Field field) { return shower()(field); }

FieldText& FieldText::operator+=(const FieldText& more) {
    parts_.insert(parts_.end(), more.parts_.begin(), more.parts_.end());
    return *this;
}

std::string FieldText::str(const std::function<std::string(Field)>& show) const {
    std::string text;
    for (const Part& part : parts_)
        text += std::holds_alternative<Field>(part) ? show(std::get<Field>(part)) : std::get<std::string>(part);
    return text;
}

}  // namespace vkphong::capture
