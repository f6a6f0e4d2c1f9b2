// A model file given where a scene is expected (docs/cli.md, "Additions"): a Scene of its
// own with the model under the root, default lights and a camera fitted to it.
#pragma once

#include "import/import.h"  // isModelFile, for the callers that choose sceneForModel
#include "scenefile/loader.h"
#include "scene/scene.h"

#include <filesystem>

namespace vkphong::scenefile {

// The model at `path` (.gltf, .glb or .obj) as a scene: its nodes under an unnamed root
// (an OBJ as one geometry item), a key light, a fill light and ambient light (values in
// docs/scene_format.md, "Model files"), the default material (defaultModelMaterial())
// where the model has none, and a camera fitted at aspect 1 looking from
// kDefaultFitDirection (Camera::fit is set: fit again with the image's aspect). A model
// that draws nothing is refused. Throws SceneError "MODEL: what"; the scene's
// loadWarnings hold the import's warnings, its inputFiles the model and its files.
// `paths`, when given, receives the nodes' JSON paths ("nodes[N]"), as loadScene gives them.
scene::Scene sceneForModel(const std::filesystem::path& path, const scene::Limits& limits = {}, NodePaths* paths = nullptr);

}  // namespace vkphong::scenefile
