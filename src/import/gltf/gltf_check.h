// Checks a glTF 2.0 document's JSON before tinygltf reads it (internal to the scene
// library): tinygltf ignores an optional property of the wrong type and checks no index
// or version, so here every property vkphong reads is checked for its type, range and
// index, with the glTF JSON path: "nodes[2].mesh: index 7 out of range (3 meshes)".
#pragma once

#include "import/json_parse.h"

#include <string>
#include <vector>

namespace vkphong::import {

// Extensions vkphong reads or may safely ignore when a file requires them.
inline constexpr const char* kSupportedGltfExtensions[] = {"KHR_mesh_quantization", "KHR_materials_emissive_strength",
                                                           "KHR_lights_punctual", "KHR_texture_transform"};

// Extensions a file may list as used that change nothing vkphong draws: not warned about.
inline constexpr const char* kHarmlessGltfExtensions[] = {"FB_ngon_encoding"};  // which triangles were one polygon

// Throws std::runtime_error "FILE: PATH: what" (FILE is `file`) on the first problem:
// "FILE: glTF 1.0 is not supported (asset.version 1); vkphong reads glTF 2.0" or another
// major version, a required extension not supported (named), a
// wrong JSON type, a number out of its range, an index past the array it names.
// Returns the warnings about what is ignored instead ("FILE: PATH: what: ignored").
std::vector<std::string> checkGltfJson(const Json& document, const std::string& file);

}  // namespace vkphong::import
