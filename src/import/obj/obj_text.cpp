#include "obj/obj_text.h"

#include "import/quoted.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace vkphong::import {
namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// "big-endian" or "little-endian" for UTF-16 text, nullptr for anything else.
const char* utf16Order(std::string_view b) {
    if (b.size() < 2) return nullptr;
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(b[i]); };
    if ((byte(0) == 0xFE && byte(1) == 0xFF) || (byte(0) == 0 && byte(1) != 0)) return "big-endian";
    if ((byte(0) == 0xFF && byte(1) == 0xFE) || (byte(0) != 0 && byte(1) == 0)) return "little-endian";
    return nullptr;
}

}  // namespace

std::string_view textOf(std::string_view bytes, const std::filesystem::path& path, const char* kind) {
    if (const char* order = utf16Order(bytes)) {
        throw std::runtime_error(path.string() + ": the file is UTF-16 (" + order + ") text; " + kind +
                                 " files are read as UTF-8 or ASCII");
    }
    if (bytes.starts_with("\xEF\xBB\xBF")) bytes.remove_prefix(3);
    return bytes;
}

std::string_view trimmedText(std::string_view s) {
    while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
    while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
    return s;
}

RealStatus readReal(std::string_view t, float& out) {
    const std::string_view unsigned_ = t.substr(!t.empty() && (t[0] == '+' || t[0] == '-') ? 1 : 0);
    if (unsigned_.empty() || !(isDigit(unsigned_[0]) || unsigned_[0] == '.')) return RealStatus::NotANumber;
    const char* first = t.data() + (t[0] == '+' ? 1 : 0);  // from_chars takes no '+'
    double value = 0.0;
    const auto [next, error] = std::from_chars(first, t.data() + t.size(), value);
    if (error == std::errc::invalid_argument || next != t.data() + t.size()) return RealStatus::NotANumber;
    if (error == std::errc::result_out_of_range) {  // from_chars leaves `value`: which way?
        value = std::strtod(std::string(t).c_str(), nullptr);
        if (!std::isinf(value)) value = 0.0;  // an underflow
    }
    out = static_cast<float>(value);
    return std::isfinite(out) ? RealStatus::Ok : RealStatus::OutOfRange;
}

std::string realError(std::string_view token, RealStatus status) {
    return inQuotes(token) + (status == RealStatus::OutOfRange ? " is out of range (a float's largest is 3.4e38)"
                                                               : " is not a number");
}

}  // namespace vkphong::import
