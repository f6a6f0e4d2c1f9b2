// An OBJ's material libraries (docs/scene_format.md, "OBJ files"): the .mtl files its
// `mtllib` lines name, each read once through io::readInputFile (so a FIFO or a device
// named there is refused, not opened), their `newmtl` entries as Phong materials with
// the map_Kd file each names. A library that does not exist is a warning, not a refusal:
// the model draws with the default material and says so.
#pragma once

#include "obj/obj_data.h"
#include "scene/scene.h"

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace vkphong::import {

// One newmtl entry.
struct MtlMaterial {
    // Ka, Kd, Ke, Ks clamped to [0, 1] ("Kd 0.5" alone is grey; missing: 0, Kd 0.6 where
    // map_Kd is given without Kd), Ns as the shininess clamped to [0, kMaxShininess]
    // (missing: 1), named as in the file. No texture: map_Kd is the importer's.
    scene::Material phong;
    std::string mapKd;  // the file name as written, spaces kept ("" for none)
    bool clamp = false;  // -clamp on
    // -o and -s (offset and scale of the texture coordinates) as TextureMap::uvTransform,
    // in vkphong's uv (v flipped, see "Texture coordinates"); the identity without them.
    glm::mat3 uvTransform{1.0f};
    std::size_t mapLine = 0;  // the map_Kd line, for messages
};

// The newmtl entries of one .mtl file's text in file order. Throws std::runtime_error
// "MTL:LINE: what" for a value that is not a number, "MTL: what" for UTF-16 text.
std::vector<MtlMaterial> readMtl(std::string_view bytes, const std::filesystem::path& path);

struct MtlLibraries {
    std::vector<MtlMaterial> materials;  // of every library, in the order read
    std::vector<std::filesystem::path> libraryOf;  // the .mtl each material came from
    std::vector<std::filesystem::path> files;      // the libraries read, each once
    // "OBJ:LINE: mtllib: PATH: No such file or directory" for each missing library, and
    // "OBJ: mtllib: ..." where a Windows-style name was read as its base name.
    std::vector<std::string> missing, warnings;
};

// Reads the libraries `lines` name, relative to the OBJ's folder: a line's whole text if
// it names a file (a name with spaces), otherwise each blank-separated name of it
// (`mtllib a.mtl b.mtl`). Throws std::runtime_error "OBJ: PATH: what" for a library that
// exists but cannot be read (not a regular file, too large, outside --confine).
MtlLibraries readMtlLibraries(const std::filesystem::path& obj, const std::vector<ObjLibraryLine>& lines);

// Whether an input that a model names is simply not there, so a warning stands in for
// it: applies --confine first (a name outside the fence is refused whether or not it
// exists, so existence never shows), then asks the file system.
bool isMissingInput(const std::filesystem::path& path);

}  // namespace vkphong::import
