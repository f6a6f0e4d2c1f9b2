// glTF 2.0 models (.gltf, .glb) as scene nodes, meshes and materials
// (docs/scene_format.md, "Imported models"): each glTF node of the default scene becomes a
// Node with its name, its matrix or translation/rotation/scale as edge operations and
// its primitives (triangles, lines or points) as geometry. Plain data; the loader and sceneForModel merge it.
#pragma once

#include "import/imported_model.h"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace vkphong::import {

// Imports the default scene (or scene 0; with no scenes, every node without a parent).
// ImportedModel::preorder gives each node's glTF index, so that warnings about their
// transforms can name the glTF node. Throws ImportError "FILE: GLTF.PATH: what".
ImportedModel importGltf(const std::filesystem::path& path, const scene::ImportBudget& budget);

}  // namespace vkphong::import
