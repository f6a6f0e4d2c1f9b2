#include "io/byte_limit.h"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace vkphong::io {

std::uint64_t byteLimitFromEnvironment(const char* name, std::uint64_t fallback, const MalformedLimit& malformed) {
    const char* text = std::getenv(name);
    if (!text || !*text) return fallback;
    std::uint64_t value = 0;
    const char* end = text + std::strlen(text);
    const auto [ptr, ec] = std::from_chars(text, end, value);
    if (ec == std::errc() && ptr == end && value != 0) return value;
    malformed(text);
    throw std::logic_error(std::string(name) + ": a malformed limit was not refused");
}

std::string bytesText(std::uint64_t bytes) {
    if (bytes < (std::uint64_t(1) << 20)) return std::to_string(bytes) + " bytes";
    char text[32];
    std::snprintf(text, sizeof text, "%.1f MiB", double(bytes) / (1024.0 * 1024.0));
    return text;
}

}  // namespace vkphong::io
