// --confine DIR (or VKPHONG_CONFINE=DIR): a fence for rendering files one does not
// trust. Every input read through input_file.h must resolve, symlinks followed, inside
// DIR; a reference outside it ("../../etc/shadow", "/proc/self/environ", a symlink
// pointing out) is refused before it is opened, whether or not it exists. Unconfined
// by default, as desktop viewers are. Set once, before any input is read.
#pragma once

#include <filesystem>

namespace vkphong::io {

// Confines every later input to `folder`, which must be a folder (else InputFileError);
// an empty path lifts the fence.
void confineInputs(const std::filesystem::path& folder);

// A folder read even when confined: vkphong's own shaders, the include fallback, are
// not the user's input. A missing folder is ignored.
void allowBeyondConfine(const std::filesystem::path& folder);

// Unconfined: `path` itself. Confined: the file it resolves to (absolute, no symlinks
// in the part that exists), to be opened instead of `path` so what was checked is what
// is read; InputFileError "PATH: outside the confine folder DIR (--confine); not read"
// when that is outside the fence.
std::filesystem::path confinedPath(const std::filesystem::path& path);

// Whether inputs are confined now.
bool inputsConfined();

}  // namespace vkphong::io
