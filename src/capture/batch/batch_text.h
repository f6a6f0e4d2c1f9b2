// Text in batch options and files (internal to the batch library): numbers read from
// whole strings only, so "3x" or "" is refused rather than read as 3 or 0; floats
// written in the shortest form that reads back as the same float; blank lines.
#pragma once

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

namespace vkphong::batch {

// `text` whole as an integer of type T, or nullopt (out of range included).
template <typename T>
std::optional<T> parseInteger(std::string_view text) {
    T value{};
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
}

// "A:B" or "I/N": the integers either side of the first `separator` (each nullopt when
// it is not one), or nullopt when there is no separator.
template <typename T>
struct IntegerPair {
    std::optional<T> first, second;
};
template <typename T>
std::optional<IntegerPair<T>> parseIntegerPair(std::string_view text, char separator) {
    const std::size_t at = text.find(separator);
    if (at == text.npos) return std::nullopt;
    return IntegerPair<T>{parseInteger<T>(text.substr(0, at)), parseInteger<T>(text.substr(at + 1))};
}

// `text` whole as a finite float ("+" allowed, as --set allows it), or nullopt.
inline std::optional<float> parseFiniteFloat(std::string_view text) {
    if (text.starts_with('+')) text.remove_prefix(1);  // from_chars refuses a leading "+"
    float value = 0.0f;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
    return value;
}

// The shortest text that reads back as `value` (valid JSON for a finite value).
inline std::string shortestText(float value) {
    char text[32];
    const auto result = std::to_chars(text, text + sizeof text, value);
    return std::string(text, result.ptr);
}

// `s` in double quotes, for messages.
inline std::string inQuotes(std::string_view s) { return std::string("\"").append(s).append("\""); }

// A line of nothing but spaces, tabs and a "\r" (of "\r\n"), which JSONL files skip.
inline bool isBlank(std::string_view line) {
    return std::all_of(line.begin(), line.end(), [](char c) { return c == ' ' || c == '\t' || c == '\r'; });
}

}  // namespace vkphong::batch
