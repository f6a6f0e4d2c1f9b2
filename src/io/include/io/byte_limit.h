// Byte limits a user may set in the environment (VKPHONG_MAX_INPUT_BYTES,
// VKPHONG_MAX_TEXTURE_BYTES), and byte counts as the messages about them write them.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace vkphong::io {

// Called with the variable's text when it is not a positive integer; must throw, so
// each limit keeps its own error type and message.
using MalformedLimit = std::function<void(const std::string& text)>;

// The positive integer of bytes in the environment variable `name`, or `fallback`
// when it is unset or empty. A malformed value is refused by `malformed`, never
// silently the fallback.
std::uint64_t byteLimitFromEnvironment(const char* name, std::uint64_t fallback, const MalformedLimit& malformed);

// "1024.0 MiB" from 1 MiB on, else "512 bytes".
std::string bytesText(std::uint64_t bytes);

}  // namespace vkphong::io
