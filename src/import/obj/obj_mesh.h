// Wavefront OBJ text to meshes, shared by loadObj (one mesh, the scene's material) and
// importObj (a mesh per material): tinyobjloader parses the text read safely; the
// faces are repaired, triangulated and indexed here (docs/scene_format.md, "OBJ files").
#pragma once

#include "scene/mesh.h"

#include <tiny_obj_loader.h>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace vkphong::import {

// What tinyobjloader parsed from one file, faces untriangulated.
struct ObjData {
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;  // what `materials` read, in file order
    std::string warnings;                        // tinyobjloader's, one a line
};

// Reads `path` with io::readInputFile and parses it. `materials` reads the mtllib
// files; without one they are skipped. Throws std::runtime_error "FILE: what".
ObjData parseObj(const std::filesystem::path& path, tinyobj::MaterialReader* materials);

// The triangles the faces become, n - 2 for each of n corners, counted before any is
// built (at most that: faces without area are dropped).
std::size_t objTriangleCount(const ObjData& data);

// The faces of one group: those whose material the caller's `groupOf` maps to `key`.
struct ObjGroup {
    int key = 0;
    scene::Mesh mesh;  // two-sided (docs/scene_format.md, "OBJ files")
};

struct ObjMeshes {
    std::vector<ObjGroup> groups;  // in the order of their first face in the file
    std::size_t repairedNormals = 0;  // distinct vn entries zero or not finite
    std::size_t droppedFaces = 0;     // faces without area
};

// Builds a mesh per group. `groupOf` maps a face's tinyobj material id (-1: none) to its
// group's key. Throws std::runtime_error "FILE: what" for an index out of range or a
// value that is not finite.
ObjMeshes buildObjMeshes(const std::filesystem::path& path, const ObjData& data,
                         const std::function<int(int)>& groupOf);

// The warnings about what building repaired or dropped, "FILE: what".
std::vector<std::string> objWarnings(const std::filesystem::path& path, const ObjMeshes& meshes);

// Refuses a file whose faces have no area at all: "FILE: no faces with area in the OBJ file".
void requireFaces(const std::filesystem::path& path, const ObjMeshes& meshes);

}  // namespace vkphong::import
