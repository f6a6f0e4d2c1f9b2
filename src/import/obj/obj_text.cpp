#include "obj/obj_text.h"

#include "import/quoted.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace vkphong::import {
namespace {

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

double outOfRangeValue(std::string_view token) {
    const double value = std::strtod(std::string(token).c_str(), nullptr);
    return std::isinf(value) ? value : 0.0;
}

std::string realError(std::string_view token, RealStatus status) {
    return inQuotes(token) + (status == RealStatus::OutOfRange ? " is out of range (a float's largest is 3.4e38)"
                                                               : " is not a number");
}

}  // namespace vkphong::import
