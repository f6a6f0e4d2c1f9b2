// Wavefront OBJ text to meshes, shared by loadObj (one mesh, the scene's material) and
// importObj (a mesh per material and primitive): obj_reader.h parses the text read
// safely; the faces are repaired, triangulated and indexed here (docs/scene_format.md, "OBJ files").
#pragma once

#include "scene/mesh.h"

#include "obj/obj_data.h"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace vkphong::import {

// Reads `path` with io::readInputFile and parses it (obj_reader.h). Throws
// std::runtime_error "FILE: what" or "FILE:LINE: what".
ObjData parseObj(const std::filesystem::path& path);

// What the elements become, counted before any is built (at most that: faces without
// area are dropped): n - 2 triangles for a face of n corners, n - 1 segments for a
// polyline, n points for a p line.
struct ObjCounts {
    std::size_t triangles = 0, segments = 0, points = 0;
};
ObjCounts objCounts(const ObjData& data);

// The elements of one group: those of one primitive whose material the caller's
// `groupOf` maps to `key`.
struct ObjGroup {
    int key = 0;
    scene::Mesh mesh;  // its primitive the group's; two-sided (docs/scene_format.md, "OBJ files")
};

struct ObjMeshes {
    std::vector<ObjGroup> groups;  // in the order of their first face in the file
    std::size_t repairedNormals = 0;  // distinct vn entries zero or not finite
    std::size_t droppedFaces = 0;     // faces without area
    std::size_t droppedLines = 0;     // l lines of one corner
    std::size_t skippedElements = 0;  // lines and points left out (facesOnly)
};

// Builds a mesh per group: faces, lines (each polyline's consecutive pairs) and points
// of one key each their own. `groupOf` maps an element's material (an index into
// ObjData::materials, -1: none) to its group's key. Lines and points have normal 0 (the
// renderer lights them without one). `facesOnly`: lines and points are left out, counted.
// Throws std::runtime_error "FILE: what" for a value that is not finite.
ObjMeshes buildObjMeshes(const std::filesystem::path& path, const ObjData& data,
                         const std::function<int(int)>& groupOf, bool facesOnly = false);

// The warnings about what building repaired or dropped, "FILE: what".
std::vector<std::string> objWarnings(const std::filesystem::path& path, const ObjMeshes& meshes);

// Refuses a file that draws nothing: "FILE: no faces with area in the OBJ file" when it
// has faces (all flat), else "FILE: the OBJ file has no faces, lines or points".
void requireElements(const std::filesystem::path& path, const ObjData& data, const ObjMeshes& meshes);

}  // namespace vkphong::import
