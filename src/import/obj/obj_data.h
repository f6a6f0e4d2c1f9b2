// What obj_reader.h reads from one OBJ file: the v, vt, vn lists and the f, l and p
// elements in file order, each run of them with its primitive and usemtl name. Plain
// lists (no vector per face), so a million-face file costs its corners and little more.
#pragma once

#include "scene/mesh.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace vkphong::import {

// One corner of an element: 0-based indices into ObjData's lists, -1 where absent.
struct ObjCorner {
    std::int32_t v = -1, vt = -1, vn = -1;
};

// Consecutive elements of one primitive and material: f lines are Triangles (polygons,
// triangulated when built), l lines Lines (polylines), p lines Points.
struct ObjRun {
    std::size_t firstElement = 0;  // the run ends where the next one starts
    scene::Primitive primitive = scene::Primitive::Triangles;
    std::int32_t material = -1;  // index into ObjData::materials, -1: before any usemtl
};

// A `mtllib` line: its text after the keyword (one name with spaces, or several names;
// obj_mtl.h decides) and where it is.
struct ObjLibraryLine {
    std::string text;
    std::size_t line = 0;
};

struct ObjData {
    std::vector<float> positions;  // x y z per v line
    std::vector<float> colors;     // r g b per v line; empty unless every v line has one
    std::vector<float> normals;    // x y z per vn line, as written (not finite: repaired later)
    std::vector<float> texcoords;  // u v per vt line
    std::vector<ObjCorner> corners;     // of every element, in file order
    std::vector<std::uint32_t> counts;  // the corners of each element
    std::vector<ObjRun> runs;           // in file order, never empty ones
    std::vector<std::string> materials;  // usemtl names, each once, in order of first use
    std::vector<ObjLibraryLine> libraries;
    std::size_t shortFaces = 0;  // f lines of fewer than three corners, dropped
    std::size_t shortLines = 0;  // l lines of fewer than two corners, dropped
};

// The element range of runs[i]: [first, end).
inline std::size_t runEnd(const ObjData& data, std::size_t i) {
    return i + 1 < data.runs.size() ? data.runs[i + 1].firstElement : data.counts.size();
}

}  // namespace vkphong::import
