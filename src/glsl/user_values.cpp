#include "glsl/user_values.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>

namespace vkphong::glsl {
namespace {

std::string memberList(const std::vector<UserMember>& members) {
    std::string list;
    for (const UserMember& m : members) list += (list.empty() ? "" : ", ") + m.name;
    return list.empty() ? "the shader declares none" : "Params members: " + list;
}

// One number, all of `text`, finite.
std::optional<float> number(std::string_view text) {
    if (text.starts_with('+')) text.remove_prefix(1);  // from_chars refuses a leading "+"
    float value = 0.0f;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
        return std::nullopt;
    return value;
}

// The member's starting value: its default, or 0 in every component.
std::vector<float> startValue(const UserMember& m) {
    if (!m.defaultValue.empty()) return m.defaultValue;
    return std::vector<float>(componentCount(m.type), 0.0f);
}

std::string placed(const UserMember& m) {
    return std::string(glslName(m.type)) + " at offset " + std::to_string(m.offset);
}

}  // namespace

std::vector<std::string> mergeUserInputs(UserInputs& into, const UserInputs& more, const std::string& moreFile) {
    std::vector<std::string> conflicts;
    for (const UserMember& m : more.members) {
        const auto same = std::find_if(into.members.begin(), into.members.end(),
                                       [&](const UserMember& o) { return o.name == m.name; });
        if (same == into.members.end()) {
            into.members.push_back(m);
        } else if (same->type != m.type || same->offset != m.offset) {
            conflicts.push_back(m.where + ": Params member \"" + m.name + "\" is " + placed(m) + ", " + same->where +
                                " declares it " + placed(*same) + " (one Params block serves every shader)");
        } else {
            same->live = same->live || m.live;
        }
    }
    for (const UserSampler& s : more.samplers) {
        const auto at = std::find_if(into.samplers.begin(), into.samplers.end(),
                                     [&](const UserSampler& o) { return o.binding == s.binding; });
        if (at == into.samplers.end()) into.samplers.push_back(s);
        else if (at->name != s.name)
            conflicts.push_back(s.where + ": set 2 binding " + std::to_string(s.binding) + " is \"" + s.name + "\", " +
                                at->where + " names it \"" + at->name + "\"");
    }
    into.paramsSize = std::max(into.paramsSize, more.paramsSize);
    if (conflicts.empty()) return conflicts;
    conflicts.insert(conflicts.begin(), moreFile + ": its set 2 disagrees with the other shaders'");
    return conflicts;
}

std::pair<std::string, std::vector<float>> parseUniform(std::string_view text) {
    const std::size_t eq = text.find('=');
    if (eq == std::string_view::npos || eq == 0)
        throw UserValueError("\"" + std::string(text) + "\": expected NAME=VALUE (a vector: NAME=X,Y,Z)");
    std::vector<float> values;
    for (std::size_t start = eq + 1;;) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        const std::optional<float> v = number(text.substr(start, comma - start));
        if (!v) throw UserValueError(std::string(text) + ": the value must be finite numbers separated by commas");
        values.push_back(*v);
        if (comma == text.size()) break;
        start = comma + 1;
    }
    return {std::string(text.substr(0, eq)), std::move(values)};
}

void UserValues::adopt(const UserInputs& inputs) {
    std::vector<std::vector<float>> values;
    for (const UserMember& m : inputs.members) {
        const auto old = std::find_if(members_.begin(), members_.end(), [&](const UserMember& o) {
            return o.name == m.name && o.type == m.type;
        });
        values.push_back(old == members_.end() ? startValue(m) : values_[std::size_t(old - members_.begin())]);
    }
    members_ = inputs.members;
    values_ = std::move(values);
    size_ = inputs.paramsSize;
}

void UserValues::set(std::string_view name, std::span<const float> value) {
    const auto m = std::find_if(members_.begin(), members_.end(), [&](const UserMember& o) { return o.name == name; });
    if (m == members_.end())
        throw UserValueError(std::string(name) + ": unknown uniform (" + memberList(members_) + ")");
    const uint32_t n = componentCount(m->type);
    if (value.size() != 1 && value.size() != n)
        throw UserValueError(std::string(name) + ": " + std::string(glslName(m->type)) + " takes " +
                             std::to_string(n) + (n == 1 ? " number" : " numbers (or one for all)") + ", got " +
                             std::to_string(value.size()));
    if (m->type == UserType::Int && value[0] != std::round(value[0]))
        throw UserValueError(std::string(name) + ": int takes a whole number");
    std::vector<float> full(n, value[0]);
    if (value.size() == n) full.assign(value.begin(), value.end());
    values_[std::size_t(m - members_.begin())] = std::move(full);
}

void UserValues::setMember(std::size_t member, std::span<const float> value) {
    std::vector<float>& v = values_.at(member);
    std::copy_n(value.begin(), std::min(value.size(), v.size()), v.begin());
}

std::vector<std::byte> UserValues::bytes() const {
    std::vector<std::byte> block(size_);
    for (std::size_t i = 0; i < members_.size(); ++i) {
        const UserMember& m = members_[i];
        for (std::size_t c = 0; c < values_[i].size(); ++c) {
            const std::size_t at = m.offset + 4 * c;
            if (at + 4 > block.size()) break;  // a dead member past the live block's end
            if (m.type == UserType::Int) {
                const auto v = static_cast<std::int32_t>(std::lround(values_[i][c]));
                std::memcpy(block.data() + at, &v, 4);
            } else {
                std::memcpy(block.data() + at, &values_[i][c], 4);
            }
        }
    }
    return block;
}

}  // namespace vkphong::glsl
