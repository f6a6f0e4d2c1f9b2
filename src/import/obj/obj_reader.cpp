#include "obj/obj_reader.h"

#include "import/quoted.h"
#include "io/huge_pages.h"
#include "obj/obj_text.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

namespace vkphong::import {
namespace {

// Which list a line or an index is about; kElement: an f, l or p line.
enum Kind { kVertex, kTexCoord, kNormal, kElement };
constexpr std::array<const char*, 3> kNames = {"vertex", "texture coordinate", "normal"};
constexpr std::array<const char*, 3> kPlurals = {"vertices", "texture coordinates", "normals"};

bool blankAt(std::string_view s, std::size_t i) { return i >= s.size() || isBlank(s[i]); }

// What a line adds to, by its keyword, looked at cheaply (no token); -1: nothing counted.
int kindOf(std::string_view line) {
    std::size_t at = 0;
    while (at < line.size() && (line[at] == ' ' || line[at] == '\t')) ++at;
    if (at >= line.size()) return -1;
    const char c = line[at];
    if (c == 'f' || c == 'l' || c == 'p') return blankAt(line, at + 1) ? kElement : -1;
    if (c != 'v') return -1;
    if (blankAt(line, at + 1)) return kVertex;
    if (!blankAt(line, at + 2)) return -1;
    return line[at + 1] == 't' ? kTexCoord : line[at + 1] == 'n' ? kNormal : -1;
}

class ObjReader {
public:
    ObjReader(std::string_view text, const std::filesystem::path& path) : text_(text), file_(path.string()) {}

    ObjData run() {
        countAndReserve();
        forEachLine(text_, [this](std::size_t number, std::string_view line) {
            line_ = number;
            readLine(line);
        });
        if (data_.colors.size() != data_.positions.size()) data_.colors.clear();  // white unless every v has one
        return std::move(data_);
    }

private:
    [[noreturn]] void fail(const std::string& what) const {
        throw std::runtime_error(file_ + ":" + std::to_string(line_) + ": " + what);
    }

    // Each list sized once from a count of its lines, not doubled as it fills (doubling
    // leaves the peak at up to twice the data); faces mostly triangles.
    void countAndReserve() {
        std::size_t elements = 0;
        forEachLine(text_, [&](std::size_t, std::string_view line) {
            const int kind = kindOf(line);
            if (kind == kElement) ++elements;
            if (kind >= 0 && kind < kElement) ++totals_[kind];
        });
        data_.positions.reserve(3 * std::size_t(totals_[kVertex]));
        data_.normals.reserve(3 * std::size_t(totals_[kNormal]));
        data_.texcoords.reserve(2 * std::size_t(totals_[kTexCoord]));
        data_.counts.reserve(elements);
        data_.corners.reserve(3 * elements);
        for (auto* floats : {&data_.positions, &data_.normals, &data_.texcoords}) io::adviseHugePages(*floats);
        io::adviseHugePages(data_.corners);
    }

    void readLine(std::string_view rest) {
        const std::string_view keyword = nextToken(rest);
        if (keyword.empty() || keyword[0] == '#') return;
        if (keyword == "f") return element(rest, scene::Primitive::Triangles);  // the most common first
        if (keyword == "v") return vertex(rest);
        if (keyword == "vn") return reals(rest, 3, 3, data_.normals, "vn", /*keepInfinite=*/true);
        if (keyword == "vt") return reals(rest, 1, 2, data_.texcoords, "vt", false);
        if (keyword == "l") return element(rest, scene::Primitive::Lines);
        if (keyword == "p") return element(rest, scene::Primitive::Points);
        if (keyword == "usemtl") return useMaterial(std::string(trimmedText(rest)));
        if (keyword == "mtllib") data_.libraries.push_back({std::string(trimmedText(rest)), line_});
        // o, g, s change nothing the meshes are built from; other keywords draw nothing here.
    }

    // The values of a line, up to a comment: `need` at least (missing ones past that 0),
    // `keep` of them stored.
    void reals(std::string_view rest, std::size_t need, std::size_t keep, std::vector<float>& into, const char* what,
               bool keepInfinite) {
        std::size_t n = 0;
        for (std::string_view t = nextToken(rest); !t.empty() && t[0] != '#'; t = nextToken(rest), ++n) {
            float value = 0.0f;
            const RealStatus status = readReal(t, value);
            if (status == RealStatus::NotANumber || (status == RealStatus::OutOfRange && !keepInfinite)) {
                fail(realError(t, status));
            }
            if (n < keep) into.push_back(value);
        }
        if (n < need) fail(std::string("a ") + what + " line needs " + std::to_string(need) + " values, got " + std::to_string(n));
        for (; n < keep; ++n) into.push_back(0.0f);
    }

    // x y z, x y z w (w is a weight of rational curves: nothing for a polygon's corner) or
    // x y z r g b, the common vertex colour extension.
    void vertex(std::string_view rest) {
        std::array<float, 6> v{};
        std::size_t n = 0;
        for (std::string_view t = nextToken(rest); !t.empty() && t[0] != '#'; t = nextToken(rest), ++n) {
            float value = 0.0f;
            if (const RealStatus status = readReal(t, value); status != RealStatus::Ok) fail(realError(t, status));
            if (n < v.size()) v[n] = value;
        }
        if (n < 3) fail("a v line needs x y z, got " + std::to_string(n) + (n == 1 ? " value" : " values"));
        data_.positions.insert(data_.positions.end(), v.begin(), v.begin() + 3);
        if (n >= 6) data_.colors.insert(data_.colors.end(), v.begin() + 3, v.end());
    }

    // Corners read in place, not tokenised first: this is most of a large file's bytes.
    void element(std::string_view rest, scene::Primitive primitive) {
        std::size_t n = 0;
        const char* at = rest.data();
        const char* const end = at + rest.size();
        for (;; ++n) {
            while (at != end && isBlank(*at)) ++at;
            if (at == end || *at == '#') break;
            if (primitive == scene::Primitive::Triangles && n == kMaxFaceCorners) {
                fail("a face of more than " + std::to_string(kMaxFaceCorners) + " corners (at most " +
                     std::to_string(kMaxFaceCorners) + " are supported)");
            }
            data_.corners.push_back(corner(at, end));
        }
        const std::size_t least = primitive == scene::Primitive::Triangles ? 3 : primitive == scene::Primitive::Lines ? 2 : 1;
        if (n < least) {  // no area, no segment: dropped, counted in a warning (an empty p is nothing)
            data_.corners.resize(data_.corners.size() - n);
            if (primitive == scene::Primitive::Triangles) ++data_.shortFaces;
            if (primitive == scene::Primitive::Lines) ++data_.shortLines;
            return;
        }
        const bool sameRun = !data_.runs.empty() && data_.runs.back().primitive == primitive &&
                             data_.runs.back().material == material_;
        if (!sameRun) data_.runs.push_back({data_.counts.size(), primitive, material_});
        data_.counts.push_back(static_cast<std::uint32_t>(n));
    }

    // "v", "v/t", "v//n" or "v/t/n" at `at`, which moves past it; an empty part ("1/",
    // "1//") is none. Read in place (std::from_chars stops at the '/').
    ObjCorner corner(const char*& at, const char* end) const {
        const char* const start = at;
        ObjCorner c;
        const auto partEnds = [&] { return at == end || isBlank(*at); };
        c.v = index(at, end, kVertex);
        if (partEnds()) return c;
        ++at;  // the '/'
        if (!partEnds() && *at != '/') c.vt = index(at, end, kTexCoord);  // else none: "1//3", "1/"
        if (partEnds()) return c;
        ++at;
        if (!partEnds()) c.vn = index(at, end, kNormal);
        if (!partEnds()) {
            fail("corner " + inQuotes(std::string_view(start, std::size_t(std::find_if(at, end, isBlank) - start))) +
                 " has more than three parts");
        }
        return c;
    }

    // The part of a corner at `at`, which moves to its end (a '/', a blank or `end`).
    // Every message is built out of line: this runs for each corner.
    std::int32_t index(const char*& at, const char* end, Kind kind) const {
        const char* const start = at;
        std::int32_t value = 0;
        const auto [next, error] = std::from_chars(at, end, value);
        at = next;
        const bool ended = next == end || *next == '/' || isBlank(*next);
        if (error == std::errc::invalid_argument || !ended) indexError(start, end, kind, " is not an integer");
        if (error == std::errc() && value == 0) indexError(start, end, kind, ": OBJ indices start at 1 (negative ones count back)");
        const bool positive = error == std::errc() ? value > 0 : *start != '-';  // from_chars leaves no value past the range
        const std::int64_t count = positive ? totals_[kind] : above(kind);
        if (error != std::errc() || value == std::numeric_limits<std::int32_t>::min() || (positive ? value > count : -value > count)) {
            const std::string where = positive ? " in the file)" : " above the line)";
            indexError(start, end, kind, " out of range (" + std::to_string(count) + " " + kPlurals[kind] + where);
        }
        return static_cast<std::int32_t>(positive ? value - 1 : count + value);
    }

    [[noreturn, gnu::cold, gnu::noinline]] void indexError(const char* start, const char* end, Kind kind,
                                                           const std::string& what) const {
        const char* stop = std::find_if(start, end, [](char c) { return c == '/' || isBlank(c); });
        fail(std::string(kNames[kind]) + " index " + inQuotes(std::string_view(start, std::size_t(stop - start))) + what);
    }

    std::int64_t above(Kind kind) const {
        if (kind == kVertex) return std::int64_t(data_.positions.size() / 3);
        return std::int64_t(kind == kNormal ? data_.normals.size() / 3 : data_.texcoords.size() / 2);
    }

    // An empty name ("usemtl" alone) is a name too: Blender writes `newmtl ` and
    // `usemtl ` for a material it has no name for.
    void useMaterial(std::string name) {
        const auto [it, added] = materialOf_.emplace(std::move(name), std::int32_t(data_.materials.size()));
        if (added) data_.materials.push_back(it->first);
        material_ = it->second;
    }

    std::string_view text_;
    std::string file_;
    std::size_t line_ = 0;
    std::array<std::int64_t, 3> totals_{};  // v, vt, vn lines in the file
    std::int32_t material_ = -1;            // of the usemtl above
    std::map<std::string, std::int32_t> materialOf_;
    ObjData data_;
};

}  // namespace

ObjData readObj(std::string_view bytes, const std::filesystem::path& path) {
    return ObjReader(textOf(bytes, path, "OBJ"), path).run();
}

}  // namespace vkphong::import
