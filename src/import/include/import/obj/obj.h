// A Wavefront OBJ as one mesh, for the scene file's {"obj": path} (the scene gives the
// material): the loader's way in to the OBJ reader.
#pragma once

#include "scene/limits.h"
#include "scene/mesh.h"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace vkphong::import {

// Loads a Wavefront OBJ as one two-sided mesh (docs/scene_format.md, "OBJ files"):
// every face ear clipped, flat Newell normals where the file gives none, zero normals
// replaced and faces without area dropped, each counted in a line added to `warnings`
// (when given). The file is read with io::readInputFile (a regular file within the
// input size limit); its mtllib lines are skipped, since materials come from the scene.
// Throws std::runtime_error naming the file on failure, also over `maxTriangles`
// triangles.
scene::Mesh loadObj(const std::filesystem::path& path, std::size_t maxTriangles = scene::kMaxObjTriangles,
             std::vector<std::string>* warnings = nullptr);

}  // namespace vkphong::import
