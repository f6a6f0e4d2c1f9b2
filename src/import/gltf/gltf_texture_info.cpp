#include "gltf/gltf_texture_info.h"

namespace vkphong::import {
namespace {

// What is wrong with a textureInfo's "index", or "" when it names one of `textures`.
std::string indexProblem(const Json& info, std::size_t textures) {
    if (!info.is_object()) return "expected an object";
    const auto index = info.find("index");
    if (index == info.end()) return "missing property \"index\"";
    if (!index->is_number_unsigned()) return "index: expected a non-negative integer, got " + index->dump();
    if (index->get<std::size_t>() >= textures) {
        return "index " + index->dump() + " out of range (" + std::to_string(textures) + " textures)";
    }
    return "";
}

void dropFrom(Json& object, const std::string& where, std::size_t textures, const char* const* keys, std::size_t n,
              const std::string& file, std::vector<std::string>& warnings) {
    if (!object.is_object()) return;  // the check names that
    for (std::size_t k = 0; k < n; ++k) {
        const auto it = object.find(keys[k]);
        if (it == object.end()) continue;
        const std::string problem = indexProblem(*it, textures);
        if (problem.empty()) continue;
        warnings.push_back(file + ": " + where + "." + keys[k] + ": " + problem + ": ignored (drawn without this map)");
        object.erase(it);
    }
}

}  // namespace

std::vector<std::string> dropUnnamedTextures(Json& document, const std::string& file) {
    std::vector<std::string> warnings;
    if (!document.is_object()) return warnings;
    const auto materials = document.find("materials");
    if (materials == document.end() || !materials->is_array()) return warnings;
    const auto textures = document.find("textures");
    const std::size_t count = textures != document.end() && textures->is_array() ? textures->size() : 0;
    static const char* const kMaterialKeys[] = {"normalTexture", "occlusionTexture", "emissiveTexture"};
    static const char* const kPbrKeys[] = {"baseColorTexture", "metallicRoughnessTexture"};
    for (std::size_t i = 0; i < materials->size(); ++i) {
        Json& m = (*materials)[i];
        const std::string where = "materials[" + std::to_string(i) + "]";
        dropFrom(m, where, count, kMaterialKeys, 3, file, warnings);
        if (m.is_object() && m.contains("pbrMetallicRoughness")) {
            dropFrom(m["pbrMetallicRoughness"], where + ".pbrMetallicRoughness", count, kPbrKeys, 2, file, warnings);
        }
    }
    return warnings;
}

}  // namespace vkphong::import
