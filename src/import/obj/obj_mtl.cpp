#include "obj/obj_mtl.h"

#include "file_reference.h"
#include "default_material.h"
#include "io/input_file.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace vkphong::import {
namespace {

glm::vec3 colour(const tinyobj::real_t (&rgb)[3]) {
    return glm::clamp(glm::vec3(float(rgb[0]), float(rgb[1]), float(rgb[2])), 0.0f, 1.0f);
}

}  // namespace

bool MtlReader::operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                           std::map<std::string, int>* byName, std::string* warnings, std::string* errors) {
    const FileReference reference = resolveFileReference(obj_.parent_path(), name);
    const std::filesystem::path& file = reference.path;
    if (std::find(files_.begin(), files_.end(), file) != files_.end()) return false;
    if (reference.warning) warnings_.push_back(obj_.string() + ": mtllib: " + *reference.warning);
    std::string text;
    try {
        text = io::readInputFile(file);
    } catch (const io::InputFileError& e) {
        throw std::runtime_error(obj_.string() + ": " + e.what());
    }
    files_.push_back(file);
    std::istringstream stream(std::move(text));
    tinyobj::LoadMtl(byName, materials, &stream, warnings, errors);
    fileOf_.resize(materials->size(), file);
    // Not "found": tinyobjloader then reads the other files of `mtllib a.mtl b.mtl` too
    // (it stops at the first it finds, treating them as alternatives; OBJ reads them all).
    return false;
}

scene::Material phongFromMtl(const tinyobj::material_t& m) {
    scene::Material out;
    out.name = m.name;
    out.ka = colour(m.ambient);
    out.kd = colour(m.diffuse);
    out.ke = colour(m.emission);
    out.ks = colour(m.specular);
    out.shininess = std::clamp(float(m.shininess), 0.0f, kMaxShininess);
    return out;
}

}  // namespace vkphong::import
