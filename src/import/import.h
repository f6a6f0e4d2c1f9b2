// The one dispatch from a model file to its importer, by the file's extension. A new
// format (PLY, STL) is a folder beside gltf/ and obj/ and one line in import.cpp.
#pragma once

#include "import/imported_model.h"
#include "scene/json_path.h"

#include <filesystem>

namespace vkphong::scene {

// Whether `path` names a model file by its extension (.gltf, .glb, .obj, any case)
// rather than a scene.
bool isModelFile(const std::filesystem::path& path);

// The model in `path`: .obj by importObj, anything else by importGltf. Its nodes' JSON
// paths start at `base` (the scene file's import node; none for a model given alone).
// Throws ImportError "FILE: what".
ImportedModel importModel(const std::filesystem::path& path, const ImportBudget& budget, const JsonPath& base = {});

}  // namespace vkphong::scene
