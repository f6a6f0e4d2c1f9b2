// Wavefront OBJ files as models (docs/scene_format.md, "Imported models (glTF 2.0)" and
// "OBJ files"), the same plain data glTF import gives: what a model file given alone and
// an `"import": "x.obj"` node become.
#pragma once

#include "import/imported_model.h"

#include <filesystem>

namespace vkphong::import {

// One root node named for the file's stem whose geometry is the file's triangles, each
// `usemtl` group its own mesh and material (from the .mtl files `mtllib` names, or
// defaultModelMaterial()). Throws ImportError "FILE: what".
ImportedModel importObj(const std::filesystem::path& path, const scene::ImportBudget& budget);

}  // namespace vkphong::import
