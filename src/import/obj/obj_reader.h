// vkphong's own Wavefront OBJ reader (docs/scene_format.md, "OBJ files"; why not
// tinyobjloader: docs/dependencies.md). One pass over the text after a cheap one that
// counts the v, vt and vn lines (a positive index may name one further down), every
// list sized once. Every refusal is "FILE:LINE: what".
#pragma once

#include "obj/obj_data.h"

#include <cstddef>
#include <filesystem>
#include <string_view>

namespace vkphong::import {

// The most corners one face may have: ear clipping costs the square of a face's corners,
// so one face of 4096 takes up to 0.6 s (random corners, edges crossing everywhere) and
// one of 16384 up to 6 s, where a file of a million triangles takes one. Real faces have
// a few dozen; assimp's box_longline.obj, a test of long lines, has 936.
inline constexpr std::size_t kMaxFaceCorners = 4096;

// Reads the OBJ text `bytes` (the file's whole content; `path` names it in messages).
// Lines read: v (x y z, an optional w ignored, or x y z r g b), vt (u, optional v and w),
// vn, f, l, p (corners "v", "v/t", "v//n", "v/t/n"; 1-based or negative indices),
// usemtl and mtllib (names to the line's end, spaces and all), comments; o, g, s and
// every other keyword (free-form geometry, vp, ...) are skipped. Throws
// std::runtime_error "FILE:LINE: what" for a value that is not a decimal or past a
// float's range (a vn one is kept, to be repaired), an index that is 0, not an integer
// or past its list, a face of more than kMaxFaceCorners corners; "FILE: what" for
// UTF-16 text.
ObjData readObj(std::string_view bytes, const std::filesystem::path& path);

}  // namespace vkphong::import
