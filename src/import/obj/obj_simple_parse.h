// A fast reader for the OBJ files large meshes mostly are: v, vn, vt and f lines, with
// o, g, s and comments, nothing else. tinyobjloader reads each line through a stream and
// keeps a vector per face: 1.3 s and ~180 MiB for a million faces (docs/performance.md).
// A file outside that subset, or with a line tinyobjloader would read otherwise than
// exactly (a number not wholly a decimal, an index it would fix up, warn about or refuse,
// a face of fewer than 3 or more than 255 corners), is left to tinyobjloader whole, so its
// refusals, warnings and repairs stay the only ones.
#pragma once

#include "obj/obj_mesh.h"

#include <string_view>

namespace vkphong::import {

// Fills `data` as tinyobj::LoadObj (untriangulated) would from `text`: one shape, no
// materials, no warnings, no smoothing groups (nothing reads them). Returns false,
// `data` then unspecified, where the file needs tinyobjloader.
bool parseSimpleObj(std::string_view text, ObjData& data);

}  // namespace vkphong::import
