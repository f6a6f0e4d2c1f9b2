#include "obj/obj_mtl.h"

#include "default_material.h"
#include "file_reference.h"
#include "import/quoted.h"
#include "io/confine.h"
#include "io/input_file.h"
#include "obj/obj_text.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <system_error>

namespace vkphong::import {
namespace {

// The texture options of a map_ line and how many values each takes (-o, -s and -t take
// one to three numbers); what follows them is the file's name.
struct MapOption {
    std::string_view name;
    int least, most;
};
constexpr std::array<MapOption, 12> kMapOptions = {{{"-blendu", 1, 1}, {"-blendv", 1, 1}, {"-cc", 1, 1},
                                                    {"-clamp", 1, 1}, {"-bm", 1, 1}, {"-boost", 1, 1},
                                                    {"-texres", 1, 1}, {"-imfchan", 1, 1}, {"-type", 1, 1},
                                                    {"-mm", 2, 2}, {"-o", 1, 3}, {"-s", 1, 3}}};

class MtlReader {
public:
    MtlReader(std::string_view text, const std::filesystem::path& path) : text_(text), file_(path.string()) {}

    std::vector<MtlMaterial> run() {
        forEachLine(text_, [this](std::size_t number, std::string_view line) {
            line_ = number;
            readLine(line);
        });
        finishMaterial();
        return std::move(out_);
    }

private:
    [[noreturn]] void fail(const std::string& what) const {
        throw std::runtime_error(file_ + ":" + std::to_string(line_) + ": " + what);
    }

    void readLine(std::string_view rest) {
        const std::string_view keyword = nextToken(rest);
        if (keyword == "newmtl") {
            finishMaterial();
            out_.emplace_back().phong.name = std::string(trimmedText(rest));
            hasKd_ = false;
            return;
        }
        if (out_.empty()) return;  // nothing to set before the first newmtl
        scene::Material& m = out_.back().phong;
        if (keyword == "Ka") colour(rest, m.ka);
        if (keyword == "Kd") colour(rest, m.kd);
        if (keyword == "Ks") colour(rest, m.ks);
        if (keyword == "Ke") colour(rest, m.ke);
        if (keyword == "Kd") hasKd_ = true;
        if (keyword == "Ns") m.shininess = std::clamp(number(nextToken(rest)), 0.0f, kMaxShininess);
        if (keyword == "map_Kd") map(rest, out_.back());
        // d, Tr, illum, Ni, Tf, the other maps: nothing vkphong's Phong model has.
    }

    // tinyobjloader's default, kept: a textured material without Kd is not black.
    void finishMaterial() {
        if (!out_.empty() && !hasKd_ && !out_.back().mapKd.empty()) out_.back().phong.kd = glm::vec3(0.6f);
    }

    float number(std::string_view token) const {
        float value = 0.0f;
        if (const RealStatus status = readReal(token, value); status != RealStatus::Ok) fail(realError(token, status));
        return value;
    }

    // "r", "r g b"; the "spectral" and "xyz" forms are skipped (no RGB without a table).
    void colour(std::string_view rest, glm::vec3& into) const {
        std::array<float, 3> rgb{};
        std::size_t n = 0;
        for (std::string_view t = nextToken(rest); !t.empty() && t[0] != '#' && n < 3; t = nextToken(rest), ++n) {
            if (n == 0 && (t == "spectral" || t == "xyz")) return;
            rgb[n] = number(t);
        }
        if (n == 0) return;
        if (n == 1) rgb[1] = rgb[2] = rgb[0];
        into = glm::clamp(glm::vec3(rgb[0], rgb[1], rgb[2]), 0.0f, 1.0f);
    }

    void map(std::string_view rest, MtlMaterial& m) const {
        glm::vec2 offset(0.0f), scale(1.0f);
        for (std::string_view peek = rest, t = nextToken(peek); !t.empty(); peek = rest, t = nextToken(peek)) {
            const auto option = std::find_if(kMapOptions.begin(), kMapOptions.end(), [&](const MapOption& o) { return o.name == t; });
            if (option == kMapOptions.end()) break;  // the name
            rest = peek;
            std::array<float, 3> values{};
            const int n = optionValues(rest, *option, values);
            if (t == "-clamp") m.clamp = n == 1 && values[0] == 1.0f;
            if (t == "-o") offset = {values[0], n > 1 ? values[1] : 0.0f};
            if (t == "-s") scale = {values[0], n > 1 ? values[1] : 1.0f};
        }
        m.mapKd = std::string(trimmedText(rest));
        m.mapLine = line_;
        // OBJ's (u, v) * scale + offset, in vkphong's v = 1 - v.
        m.uvTransform = glm::mat3(glm::vec3(scale.x, 0, 0), glm::vec3(0, scale.y, 0),
                                  glm::vec3(offset.x, 1.0f - scale.y - offset.y, 1));
    }

    // The option's values, consumed: numbers, "on" read as 1 and "off" as 0, other words
    // (-imfchan's channel, -type's kind) as 0.
    int optionValues(std::string_view& rest, const MapOption& option, std::array<float, 3>& values) const {
        int n = 0;
        for (std::string_view peek = rest, t = nextToken(peek); n < option.most && !t.empty(); peek = rest, t = nextToken(peek)) {
            float value = 0.0f;
            const bool isNumber = readReal(t, value) == RealStatus::Ok;
            if (!isNumber && n >= option.least) break;  // -o 0.5 NAME: the name follows
            values[std::size_t(n++)] = isNumber ? value : t == "on" ? 1.0f : 0.0f;
            rest = peek;
        }
        if (n < option.least) fail(std::string(option.name) + " needs a value");
        return n;
    }

    std::string_view text_;
    std::string file_;
    std::size_t line_ = 0;
    bool hasKd_ = false;
    std::vector<MtlMaterial> out_;
};

// The files a mtllib line names: its whole text if that is a file, else each name.
std::vector<std::string> libraryNames(const std::filesystem::path& folder, const std::string& text) {
    std::error_code error;
    if (std::filesystem::exists(resolveFileReference(folder, text, true).path, error)) return {text};
    std::vector<std::string> names;
    std::string_view rest = text;
    for (std::string_view t = nextToken(rest); !t.empty(); t = nextToken(rest)) names.emplace_back(t);
    return names;
}

}  // namespace

std::vector<MtlMaterial> readMtl(std::string_view bytes, const std::filesystem::path& path) {
    return MtlReader(textOf(bytes, path, "MTL"), path).run();
}

bool isMissingInput(const std::filesystem::path& path) {
    if (io::inputsConfined()) (void)io::confinedPath(path);  // throws outside the fence
    std::error_code error;
    return !std::filesystem::exists(path, error);
}

MtlLibraries readMtlLibraries(const std::filesystem::path& obj, const std::vector<ObjLibraryLine>& lines) {
    MtlLibraries out;
    const std::string file = obj.string();
    std::vector<std::filesystem::path> seen;  // read or missing: each named once
    for (const ObjLibraryLine& line : lines) {
        for (const std::string& name : libraryNames(obj.parent_path(), line.text)) {
            const FileReference reference = resolveFileReference(obj.parent_path(), name, true);
            const std::filesystem::path& path = reference.path;
            if (std::find(seen.begin(), seen.end(), path) != seen.end()) continue;
            seen.push_back(path);
            if (reference.warning) out.warnings.push_back(file + ": mtllib: " + *reference.warning);
            std::string bytes;
            try {
                if (isMissingInput(path)) {
                    out.missing.push_back(file + ":" + std::to_string(line.line) + ": mtllib: " + path.string() +
                                          ": No such file or directory");
                    continue;
                }
                bytes = io::readInputFile(path);
            } catch (const io::InputFileError& e) {
                throw std::runtime_error(file + ": " + e.what());
            }
            out.files.push_back(path);
            for (MtlMaterial& m : readMtl(bytes, path)) {
                out.materials.push_back(std::move(m));
                out.libraryOf.push_back(path);
            }
        }
    }
    return out;
}

}  // namespace vkphong::import
