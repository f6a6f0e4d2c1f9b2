#include "import/import.h"

#include "gltf/gltf_import.h"
#include "obj/obj_import.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace vkphong::import {
namespace {

std::string lowerExtension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

}  // namespace

bool isModelFile(const std::filesystem::path& path) {
    const std::string ext = lowerExtension(path);
    return ext == ".gltf" || ext == ".glb" || ext == ".obj";
}

ImportedModel importModel(const std::filesystem::path& path, const scene::ImportBudget& budget) {
    return lowerExtension(path) == ".obj" ? importObj(path, budget) : importGltf(path, budget);
}

}  // namespace vkphong::import
