// The binary glTF container (.glb) split into its JSON and BIN chunks, with every length
// checked against the file, before tinygltf or the JSON parser sees a byte of it.
#pragma once

#include <string>
#include <string_view>

namespace vkphong::import {

struct GlbChunks {
    std::string_view json;
    std::string_view bin;  // empty when the file has no BIN chunk
};

// Whether `bytes` start with the GLB magic "glTF".
bool isGlb(std::string_view bytes);

// The chunks of a GLB file; throws std::runtime_error "FILE: what" (FILE is `file`) for a
// header or chunk that does not fit the file, a version other than 2, or a first chunk
// that is not JSON.
GlbChunks splitGlb(std::string_view bytes, const std::string& file);

}  // namespace vkphong::import
