#include "obj/obj_text_check.h"

#include "import/json_parse.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

namespace vkphong::import {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

// The next blank-separated token of `line`, consumed; empty at its end.
std::string_view token(std::string_view& line) {
    std::size_t at = 0;
    while (at < line.size() && isBlank(line[at])) ++at;
    std::size_t end = at;
    while (end < line.size() && !isBlank(line[end])) ++end;
    const std::string_view out = line.substr(at, end - at);
    line.remove_prefix(end);
    return out;
}

// Which of v, vt, vn a line or an index is about.
enum Kind { kVertex, kTexCoord, kNormal };
constexpr std::array<const char*, 3> kNames = {"vertex", "texture coordinate", "normal"};
constexpr std::array<const char*, 3> kPlurals = {"vertices", "texture coordinates", "normals"};

// Whether the decimal `t` (whole, as std::from_chars read it) is beyond a float's range;
// an underflow reads as 0, as tinyobjloader has it.
bool tooLarge(std::string_view t, double value, std::errc error) {
    if (error == std::errc::result_out_of_range) return std::isinf(std::strtod(std::string(t).c_str(), nullptr));
    return !std::isfinite(static_cast<float>(value));
}

class ObjTextCheck {
public:
    ObjTextCheck(std::string_view text, const std::filesystem::path& path) : text_(text), file_(path.string()) {}

    void run() {
        forEachLine([this](std::string_view keyword, std::string_view) { countLine(keyword, totals_); });
        forEachLine([this](std::string_view keyword, std::string_view rest) {
            if (keyword == "v") reals(rest, 6, true);  // x y z, or x y z r g b
            if (keyword == "vn") reals(rest, 3, false);  // past the range: repaired as a zero one (obj_mesh.h)
            if (keyword == "vt") reals(rest, 3, true);
            if (keyword == "f") face(rest);
            countLine(keyword, above_);
        });
    }

private:
    [[noreturn]] void fail(const std::string& what) const {
        throw std::runtime_error(file_ + ":" + std::to_string(line_) + ": " + what);
    }

    // Calls `visit(keyword, rest)` for every line, line_ set to its number (1-based).
    template <typename Visit>
    void forEachLine(Visit visit) {
        line_ = 0;
        for (std::size_t at = 0; at < text_.size();) {
            std::size_t end = text_.find('\n', at);
            if (end == std::string_view::npos) end = text_.size();
            std::string_view rest = text_.substr(at, end - at);
            ++line_;
            visit(token(rest), rest);
            at = end + 1;
        }
    }

    static void countLine(std::string_view keyword, std::array<std::int64_t, 3>& counts) {
        if (keyword == "v") ++counts[kVertex];
        if (keyword == "vt") ++counts[kTexCoord];
        if (keyword == "vn") ++counts[kNormal];
    }

    // Up to `most` values, each a decimal (a sign, digits or '.', as tinyobjloader
    // starts one), finite as a float if `inRange`; extra tokens are tinyobjloader's to ignore.
    void reals(std::string_view rest, int most, bool inRange) const {
        for (int i = 0; i < most; ++i) {
            const std::string_view t = token(rest);
            if (t.empty() || t[0] == '#') return;
            const std::string_view digits = t.substr(t[0] == '+' || t[0] == '-' ? 1 : 0);
            double value = 0.0;
            const char* first = t.data() + (t[0] == '+' ? 1 : 0);
            const auto [next, error] = std::from_chars(first, t.data() + t.size(), value);
            const bool decimal = !digits.empty() && (isDigit(digits[0]) || digits[0] == '.');
            if (!decimal || error == std::errc::invalid_argument || next != t.data() + t.size()) {
                fail(inQuotes(t) + " is not a number");
            }
            if (inRange && tooLarge(t, value, error)) {
                fail(inQuotes(t) + " is out of range (a float's largest is 3.4e38)");
            }
        }
    }

    // Corners "v", "v/t", "v//n" or "v/t/n".
    void face(std::string_view rest) const {
        for (std::string_view corner = token(rest); !corner.empty(); corner = token(rest)) {
            for (const Kind kind : {kVertex, kTexCoord, kNormal}) {
                const std::size_t slash = corner.find('/');
                const std::string_view part = corner.substr(0, slash);
                if (!part.empty() || kind == kVertex) index(part, kind);  // "1//3" has no vt
                if (slash == std::string_view::npos) break;
                corner.remove_prefix(slash + 1);
            }
        }
    }

    void index(std::string_view part, Kind kind) const {
        const std::string name = std::string(kNames[kind]) + " index ";
        std::int64_t value = 0;
        const auto [next, error] = std::from_chars(part.data(), part.data() + part.size(), value);
        if (error == std::errc::invalid_argument || next != part.data() + part.size()) {
            fail(name + inQuotes(part) + " is not an integer");
        }
        const bool huge = error == std::errc::result_out_of_range || value > std::numeric_limits<int>::max() ||
                          value < -std::numeric_limits<int>::max();
        const bool positive = huge ? part[0] != '-' : value > 0;  // from_chars leaves no value past the range
        const std::int64_t count = positive ? totals_[kind] : above_[kind];
        if (value == 0 || huge || (positive ? value > count : -value > count)) {
            const std::string where = positive ? " in the file)" : " above the line)";
            fail(name + inQuotes(part) + " out of range (" + std::to_string(count) + " " + kPlurals[kind] + where);
        }
    }

    std::string_view text_;
    std::string file_;
    std::size_t line_ = 0;
    std::array<std::int64_t, 3> totals_{};  // v, vt, vn lines in the file
    std::array<std::int64_t, 3> above_{};   // above the current line
};

}  // namespace

void checkObjText(std::string_view text, const std::filesystem::path& path) { ObjTextCheck(text, path).run(); }

}  // namespace vkphong::import
