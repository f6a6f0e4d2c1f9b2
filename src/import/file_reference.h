// A file named inside a model (a glTF buffer or image uri, an OBJ mtllib or map_Kd
// name) as a path beside it. Files made on Windows name their files as "C:\models\tex.png"
// or "textures\tex.png", which name nothing here: as assimp and Blender do, such a name
// that does not resolve is tried as its base name in the referencing file's folder.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace vkphong::import {

struct FileReference {
    std::filesystem::path path;          // the file to read (its error names this path)
    std::optional<std::string> warning;  // set when the base name stood in for the name
};

// `name` (decoded, as written) relative to `folder`; when it has a drive letter or a
// backslash and that path is not a file inside `folder`: if `backslashSeparates` (OBJ
// and MTL names, which Windows tools write with them) and there is no drive letter, the
// name with its backslashes read as separators if that is a file inside `folder` (no
// warning: that is the path the file means); else folder / its base name if that one
// exists, with the warning "NAME: no such file; using PATH (the name's base name
// beside the model)". Nothing outside `folder` is looked at.
FileReference resolveFileReference(const std::filesystem::path& folder, const std::string& name,
                                   bool backslashSeparates = false);

}  // namespace vkphong::import
