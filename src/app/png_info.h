// `vkphong info FILE.png`: the vkphong metadata a PNG carries, one "key: value" a line.
#pragma once

#include <filesystem>

namespace vkphong::app {

// Exit 0, with a note when the file has no vkphong metadata; 2 when it is missing or
// not a PNG.
int runPngInfo(const std::filesystem::path& path);

}  // namespace vkphong::app
