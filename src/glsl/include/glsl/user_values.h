// The values of a shader's Params members (docs/cli.md, "Shader playground"): each
// member starts at its default (the comment's, or 0), `--uniform` sets one, the viewer's
// sliders move them, and a hot reload keeps the value of every member still declared
// with the same type. They are packed into the block's bytes at the reflected offsets.
#pragma once

#include "glsl/user_inputs.h"

#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace vkphong::glsl {

// A --uniform that is malformed or names no member, in the library's own words ("x=1:
// unknown uniform (Params members: wobble, tint)"); the command line adds the option.
class UserValueError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// The Params members and samplers of another shader of the same run into `into`: one
// Params block and one set 2 serve every shader. A member both declare must have one type
// and offset, a binding one sampler name; else a "file: message" line per conflict
// (`more` compiled from `moreFile`). The mode reads stay `into`'s.
std::vector<std::string> mergeUserInputs(UserInputs& into, const UserInputs& more, const std::string& moreFile);

// "NAME=VALUE" or "NAME=X,Y,Z": the name and the numbers; throws UserValueError.
std::pair<std::string, std::vector<float>> parseUniform(std::string_view text);

class UserValues {
public:
    // A (re)compiled shader's members: one that was there with the same type keeps its
    // value (a --uniform's or a slider's); the others take their default.
    void adopt(const UserInputs& inputs);

    // `--uniform NAME=...`: one number for every component, or one per component; an
    // int member takes an integer. Throws UserValueError naming the problem.
    void set(std::string_view name, std::span<const float> value);
    // A slider: `member` indexes members(); `value` has its component count.
    void setMember(std::size_t member, std::span<const float> value);

    const std::vector<UserMember>& members() const { return members_; }
    std::span<const float> value(std::size_t member) const { return values_.at(member); }
    // The Params block as the shader reads it: paramsSize bytes, std140.
    std::vector<std::byte> bytes() const;

private:
    std::vector<UserMember> members_;
    std::vector<std::vector<float>> values_;  // by member, componentCount each
    uint32_t size_ = 0;
};

}  // namespace vkphong::glsl
