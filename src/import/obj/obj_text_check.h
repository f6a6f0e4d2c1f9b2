// The OBJ numbers tinyobjloader would read otherwise than they are written, refused
// with FILE:LINE before it parses: it reads "nan", "inf" and other text as 0, a face
// index past INT_MAX wraps (atoi), and an index past its list is caught only later,
// without a line. The fast reader (obj_simple_parse.h) never reads such lines.
#pragma once

#include <filesystem>
#include <string_view>

namespace vkphong::import {

// Throws std::runtime_error "FILE:LINE: what" for the first v, vn or vt value that is
// not a finite float written as a decimal, or the first f index that is 0, not an
// integer, or past the elements of its kind (positive ones: in the file; negative ones:
// above the line). Quoted text is cut to 80 characters.
void checkObjText(std::string_view text, const std::filesystem::path& path);

}  // namespace vkphong::import
