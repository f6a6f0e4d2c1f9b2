// The text layer the OBJ and MTL readers share: the encoding check, lines, blank-
// separated tokens and decimals read exactly (std::from_chars), each refusal in words
// the reader prefixes with FILE:LINE.
#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace vkphong::import {

// `bytes` as text to read: a UTF-8 byte order mark skipped. UTF-16 text (a byte order
// mark, or a NUL as the first or second byte) throws std::runtime_error "FILE: the file
// is UTF-16 (big-endian) text; `kind` files are read as UTF-8 or ASCII": read byte by
// byte, every other byte is a NUL and nothing would parse.
std::string_view textOf(std::string_view bytes, const std::filesystem::path& path, const char* kind);

// Space, tab, and the \r of a CRLF line end (\v and \f as C's isspace has them).
inline bool isBlank(char c) { return c == ' ' || (c >= '\t' && c <= '\r' && c != '\n'); }

// The next blank-separated token of `rest`, consumed; empty at its end. Inline: the
// readers call it for every number and corner of a file.
inline std::string_view nextToken(std::string_view& rest) {
    std::size_t at = 0;
    while (at < rest.size() && isBlank(rest[at])) ++at;
    std::size_t end = at;
    while (end < rest.size() && !isBlank(rest[end])) ++end;
    const std::string_view out = rest.substr(at, end - at);
    rest.remove_prefix(end);
    return out;
}

// `s` without blanks at either end.
std::string_view trimmedText(std::string_view s);

// Calls visit(number, line) for every line (1-based), '\n' ending one. A file of old Mac
// text (lone '\r' line ends, no '\n') is split at '\r' instead.
template <typename Visit>
void forEachLine(std::string_view text, Visit&& visit) {
    const char end = text.find('\n') == std::string_view::npos && text.find('\r') != std::string_view::npos ? '\r' : '\n';
    std::size_t number = 0;
    for (std::size_t at = 0; at < text.size();) {
        std::size_t next = text.find(end, at);
        if (next == std::string_view::npos) next = text.size();
        visit(++number, text.substr(at, next - at));
        at = next + 1;
    }
}

// What a decimal std::from_chars found out of a double's range is: infinite (an
// overflow, signed) or 0 (an underflow); from_chars leaves its value unset.
double outOfRangeValue(std::string_view token);

// A decimal as OBJ writers print them: an optional sign, then digits or '.', an optional
// exponent ("-1", "+.5", "2.", "1e-3"), the whole token. "nan", "inf", "0x1p3" are not.
enum class RealStatus { Ok, NotANumber, OutOfRange };
// An underflow reads as 0; past a float's range is OutOfRange, `out` then infinite.
// Inline, as nextToken: it runs for every value of a file.
inline RealStatus readReal(std::string_view t, float& out) {
    const std::string_view unsigned_ = t.substr(!t.empty() && (t[0] == '+' || t[0] == '-') ? 1 : 0);
    if (unsigned_.empty() || !((unsigned_[0] >= '0' && unsigned_[0] <= '9') || unsigned_[0] == '.')) {
        return RealStatus::NotANumber;
    }
    const char* first = t.data() + (t[0] == '+' ? 1 : 0);  // from_chars takes no '+'
    double value = 0.0;
    const auto [next, error] = std::from_chars(first, t.data() + t.size(), value);
    if (error == std::errc::invalid_argument || next != t.data() + t.size()) return RealStatus::NotANumber;
    if (error == std::errc::result_out_of_range) value = outOfRangeValue(t);
    out = static_cast<float>(value);
    return std::isfinite(out) ? RealStatus::Ok : RealStatus::OutOfRange;
}

// The message for a token readReal refused: "\"x\" is not a number" or "\"1e39\" is out
// of range (a float's largest is 3.4e38)".
std::string realError(std::string_view token, RealStatus status);

}  // namespace vkphong::import
