#include "obj/obj_simple_parse.h"

#include "io/huge_pages.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

namespace vkphong::import {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

// The rest of one line, its '\n' and a '\r' before it left out.
struct Line {
    const char* at;
    const char* end;

    void skipBlanks() {
        while (at != end && isBlank(*at)) ++at;
    }
    bool atTokenEnd() const { return at == end || isBlank(*at); }
};

// A decimal as tinyobjloader's parser takes it: digits first (after a '-'), since it
// reads ".5" and "+1" otherwise than std::from_chars would; finite as a float.
bool readReal(Line& line, float& out) {
    line.skipBlanks();
    const char* digits = line.at != line.end && *line.at == '-' ? line.at + 1 : line.at;
    if (digits == line.end || !isDigit(*digits)) return false;
    double value = 0.0;
    const auto [next, error] = std::from_chars(line.at, line.end, value);
    line.at = next;
    out = static_cast<float>(value);
    return error == std::errc() && line.atTokenEnd() && std::isfinite(out);
}

template <std::size_t N>
bool readReals(Line line, std::vector<tinyobj::real_t>& into) {
    for (std::size_t i = 0; i < N; ++i) {
        float v = 0.0f;
        if (!readReal(line, v)) return false;
        into.push_back(v);
    }
    line.skipBlanks();
    return line.at == line.end;  // "v x y z r g b" and "vt u v w" are tinyobjloader's
}

// One index of a corner, 1-based or negative (from the end) as OBJ has it, to tinyobj's
// 0-based one; refused unless it names an element already read, so tinyobjloader's
// warning about indices past the end is never due.
bool readIndex(Line& line, int count, int& out) {
    int value = 0;
    const auto [next, error] = std::from_chars(line.at, line.end, value);
    if (error != std::errc() || next == line.at) return false;
    line.at = next;
    out = value > 0 ? value - 1 : count + value;
    return value != 0 && out >= 0 && out < count;
}

// "v", "v/t", "v//n" or "v/t/n".
bool readCorner(Line& line, const tinyobj::attrib_t& a, tinyobj::index_t& c) {
    c = {-1, -1, -1};
    if (!readIndex(line, int(a.vertices.size() / 3), c.vertex_index)) return false;
    if (line.atTokenEnd()) return true;
    if (*line.at++ != '/' || line.at == line.end) return false;
    if (*line.at != '/') {
        if (!readIndex(line, int(a.texcoords.size() / 2), c.texcoord_index)) return false;
        if (line.atTokenEnd()) return true;
        if (*line.at != '/') return false;
    }
    if (++line.at == line.end) return false;
    return readIndex(line, int(a.normals.size() / 3), c.normal_index) && line.atTokenEnd();
}

bool readFace(Line line, const tinyobj::attrib_t& a, tinyobj::mesh_t& mesh) {
    std::size_t corners = 0;
    for (line.skipBlanks(); line.at != line.end; line.skipBlanks(), ++corners) {
        tinyobj::index_t c;
        if (!readCorner(line, a, c)) return false;
        mesh.indices.push_back(c);
    }
    if (corners < 3 || corners > 255) return false;  // tinyobjloader drops or wraps them
    mesh.num_face_vertices.push_back(static_cast<unsigned char>(corners));
    mesh.material_ids.push_back(-1);
    return true;
}

// The keyword, then a blank (tinyobjloader's test for every keyword but usemtl).
bool starts(const Line& line, std::string_view keyword) {
    const auto size = static_cast<std::size_t>(line.end - line.at);
    return size > keyword.size() && std::memcmp(line.at, keyword.data(), keyword.size()) == 0 &&
           isBlank(line.at[keyword.size()]);
}

bool readLine(Line line, ObjData& data) {
    if (line.at != line.end && line.end[-1] == '\r') --line.end;
    line.skipBlanks();
    if (line.at == line.end || *line.at == '#') return true;
    tinyobj::attrib_t& a = data.attrib;
    Line rest{line.at + 2, line.end};
    if (starts(line, "v")) return readReals<3>({line.at + 1, line.end}, a.vertices);
    if (starts(line, "vn")) return readReals<3>(rest, a.normals);
    if (starts(line, "vt")) return readReals<2>(rest, a.texcoords);
    if (starts(line, "f")) return readFace({line.at + 1, line.end}, a, data.shapes.front().mesh);
    // Object and group names and smoothing groups change nothing the meshes are built from.
    return starts(line, "o") || starts(line, "g") || starts(line, "s");
}

// Each vector sized once from a count of its lines (a cheap pass over the bytes), not
// doubled as it fills: doubling would leave the peak at up to twice the data. A number
// or an index takes two bytes at least ("1 "): a file of bare "f" lines reserves no more.
void reserve(std::string_view text, ObjData& data) {
    std::size_t v = 0, vn = 0, vt = 0, f = 0;
    for (std::size_t at = 0; at + 2 < text.size();) {
        if (text[at] == 'v') {
            v += text[at + 1] == ' ';
            vn += text[at + 1] == 'n';
            vt += text[at + 1] == 't';
        }
        f += text[at] == 'f';
        const std::size_t next = text.find('\n', at);
        if (next == std::string_view::npos) break;
        at = next + 1;
    }
    const std::size_t most = text.size() / 2;
    data.attrib.vertices.reserve(std::min(3 * v, most));
    data.attrib.normals.reserve(std::min(3 * vn, most));
    data.attrib.texcoords.reserve(std::min(2 * vt, most));
    tinyobj::mesh_t& mesh = data.shapes.front().mesh;
    mesh.indices.reserve(std::min(3 * f, most));  // triangles mostly; more corners grow it
    mesh.num_face_vertices.reserve(std::min(f, most));
    mesh.material_ids.reserve(std::min(f, most));
    for (const auto* floats : {&data.attrib.vertices, &data.attrib.normals, &data.attrib.texcoords}) io::adviseHugePages(*floats);
    io::adviseHugePages(mesh.indices);
}

}  // namespace

bool parseSimpleObj(std::string_view text, ObjData& data) {
    data = ObjData();
    data.shapes.emplace_back();
    reserve(text, data);
    for (std::size_t at = 0; at < text.size();) {
        std::size_t end = text.find('\n', at);
        if (end == std::string_view::npos) end = text.size();
        if (!readLine({text.data() + at, text.data() + end}, data)) return false;
        at = end + 1;
    }
    // tinyobjloader keeps no shape without faces.
    if (data.shapes.front().mesh.indices.empty()) data.shapes.clear();
    return true;
}

}  // namespace vkphong::import
