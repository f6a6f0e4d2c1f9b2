#include "terminal_text.h"

#include <cstdint>
#include <cstdio>

namespace vkphong::app {
namespace {

void appendHex(std::string& out, std::string_view bytes) {
    for (const char c : bytes) {
        char hex[5];
        std::snprintf(hex, sizeof hex, "\\x%02x", unsigned(static_cast<unsigned char>(c)));
        out += hex;
    }
}

// The length of the valid UTF-8 sequence at the start of `s` (shortest form, no
// surrogates, at most U+10FFFF), or 0.
std::size_t utf8Length(std::string_view s) {
    const auto byte = [&](std::size_t i) { return uint8_t(static_cast<unsigned char>(s[i])); };
    const uint8_t lead = byte(0);
    const std::size_t length = lead >= 0xf0 ? 4 : lead >= 0xe0 ? 3 : lead >= 0xc2 ? 2 : 0;
    if (length == 0 || lead > 0xf4 || s.size() < length) return 0;
    for (std::size_t i = 1; i < length; ++i)
        if ((byte(i) & 0xc0) != 0x80) return 0;
    const uint8_t second = byte(1);
    if (lead == 0xe0 && second < 0xa0) return 0;  // overlong
    if (lead == 0xed && second >= 0xa0) return 0;  // a surrogate
    if (lead == 0xf0 && second < 0x90) return 0;  // overlong
    if (lead == 0xf4 && second >= 0x90) return 0;  // past U+10FFFF
    if (lead == 0xc2 && second < 0xa0) return 0;   // C1 controls, U+0080..U+009F: escaped
    return length;
}

}  // namespace

std::string escapedForTerminal(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t at = 0; at < text.size();) {
        const char c = text[at];
        if (c == '\n') out += "\\n";
        else if (c == '\r') out += "\\r";
        else if (c == '\t') out += "\\t";
        else if (static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7f) out += c;
        else if (const std::size_t length = static_cast<unsigned char>(c) < 0x80 ? 0 : utf8Length(text.substr(at))) {
            out.append(text.substr(at, length));
            at += length;
            continue;
        } else appendHex(out, text.substr(at, 1));
        ++at;
    }
    return out;
}

}  // namespace vkphong::app
