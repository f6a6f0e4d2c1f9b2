// A name or value from a file, quoted for a message and cut to one line's worth.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace vkphong::import {

// `s` in double quotes, for messages: at most kMaxQuoted characters of it, then "...",
// so a message never echoes more than a line of what a file holds.
inline constexpr std::size_t kMaxQuoted = 80;
std::string inQuotes(std::string_view s);

}  // namespace vkphong::import
