// The comment on a Params member's line: `float wobble; // range 0 2 default 0.5`.
// A comment whose first word is `range` or `default` is the member's settings and is
// read strictly; any other comment is an author's note and ignored.
#pragma once

#include "glsl/user_inputs.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vkphong::glsl {

struct MemberComment {
    std::optional<UserRange> range;
    std::vector<float> defaultValue;  // componentCount(type) values; empty: none given
    std::string error;                // a message without the place; empty: fine
};

// Reads the `//` comment of `line` (the member's source line) for a member of `type`.
MemberComment parseMemberComment(std::string_view line, UserType type);

}  // namespace vkphong::glsl
