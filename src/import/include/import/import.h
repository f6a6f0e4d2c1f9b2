// The one dispatch from a model file to its importer, by the file's extension. A new
// format (PLY, STL) is a folder beside gltf/ and obj/ and one line in import.cpp.
#pragma once

#include "import/imported_model.h"

#include <filesystem>

namespace vkphong::import {

// Whether `path` names a model file by its extension (.gltf, .glb, .obj, any case)
// rather than a scene.
bool isModelFile(const std::filesystem::path& path);

// The model in `path`: .obj by importObj, anything else by importGltf.
// Throws ImportError "FILE: what".
ImportedModel importModel(const std::filesystem::path& path, const scene::ImportBudget& budget);

}  // namespace vkphong::import
