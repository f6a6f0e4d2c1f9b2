// A .gltf or .glb file read into tinygltf's model (internal to the scene library): the
// file and every external buffer and image it names are read through io::readInputFile
// (regular files within the input size limit), and the JSON is checked first
// (gltf_check.h), so tinygltf only ever sees bytes vkphong has read and checked.
#pragma once

#include <tiny_gltf.h>

#include <filesystem>
#include <string>
#include <vector>

namespace vkphong::import {

struct GltfFile {
    tinygltf::Model model;
    // The file, then each external buffer and image in file order, as opened.
    std::vector<std::filesystem::path> files;
    // "FILE: images[0].uri: ..." for a Windows-style name read as its base name (file_reference.h).
    std::vector<std::string> warnings;
};

// Throws std::runtime_error "PATH: ...": "model.gltf: buffers[0].uri: models/a.bin: No
// such file or directory", "model.gltf: glTF 1.0 is not supported (asset.version 1); ...",
// "model.gltf: buffers[0].uri: invalid base64 at character 9 of the data: URI"; messages
// quote no more than 80 characters of the file and no byte of a buffer; tinygltf's own
// are put in these words (gltf_reader_error.h).
// The buffers' bytes are checked against their byteLength; images are read (so that a
// viewer can watch them) and kept encoded in Image::image: one that cannot be read is a
// warning and has no bytes (its maps are left off, gltf_texture.h).
GltfFile readGltfFile(const std::filesystem::path& path);

}  // namespace vkphong::import
