// An OBJ's material libraries: the .mtl files its `mtllib` lines name, read for
// tinyobjloader through io::readInputFile (so a FIFO or device named there is refused,
// not opened), and their materials as Phong materials (docs/scene_format.md, "OBJ files").
#pragma once

#include "scene/scene.h"

#include <tiny_obj_loader.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace vkphong::import {

class MtlReader final : public tinyobj::MaterialReader {
public:
    // `obj` is the OBJ file: mtllib names are relative to its folder, and errors name it.
    explicit MtlReader(std::filesystem::path obj) : obj_(std::move(obj)) {}

    // Reads the library `name` (once however often named) and appends its materials.
    // Throws std::runtime_error "OBJ: MTL: what" when the file cannot be read: a model
    // without its materials would look wrong without saying why.
    bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* byName, std::string* warnings, std::string* errors) override;

    // The libraries read, each once, in the order read.
    const std::vector<std::filesystem::path>& files() const { return files_; }
    // The library that defined materials[i]: map_Kd paths are relative to its folder.
    const std::filesystem::path& fileOf(std::size_t material) const { return fileOf_.at(material); }
    // "OBJ: mtllib: ..." for a Windows-style name read as its base name (file_reference.h).
    const std::vector<std::string>& warnings() const { return warnings_; }

private:
    std::filesystem::path obj_;
    std::vector<std::string> warnings_;
    std::vector<std::filesystem::path> files_;
    std::vector<std::filesystem::path> fileOf_;
};

// Ka, Kd, Ke, Ks as ka, kd, ke, ks (clamped to [0, 1]) and Ns as the shininess (clamped
// to [0, kMaxShininess]), named as in the file. No texture: map_Kd is the importer's.
scene::Material phongFromMtl(const tinyobj::material_t& m);

}  // namespace vkphong::import
