// The loader's JSON parse (internal to the scene library): syntax errors and numbers out
// of range with line:column; a key given twice in one object and nesting past the limit
// with their JSON path, since nlohmann keeps the last of two keys silently.
#pragma once

#include "scene/limits.h"
#include "import/quoted.h"
#include "import/scene_error.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <string_view>

namespace vkphong::import {

using Json = nlohmann::ordered_json;  // keeps file order for parameters and materials

// Comments are ignored wherever they appear: keys starting with "_", and "comment".
inline bool isComment(std::string_view key) { return key.starts_with('_') || key == "comment"; }

// Deeper nesting is refused while parsing, before it costs memory: room for
// kMaxNodeDepth nodes (two levels each: the children array and the node) and for what
// the deepest of them holds.
inline constexpr std::size_t kMaxJsonDepth = 2 * scene::kMaxNodeDepth + 100;

// The document in `text`; messages start with `file`.
Json parseJson(std::string_view text, const std::string& file);

}  // namespace vkphong::import
