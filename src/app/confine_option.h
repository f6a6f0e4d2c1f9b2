// --confine DIR, or VKPHONG_CONFINE=DIR when the option is not given: the fence of
// io/confine.h around every file the command reads (docs/limits.md, "Rendering
// untrusted files").
#pragma once

#include <filesystem>

namespace vkphong::app {

// Puts the fence up, before anything is read; vkphong's own shader folder stays
// readable. Neither given: unconfined. Throws io::InputFileError for a DIR that is not
// a folder.
void confineInputsAsAsked(const std::filesystem::path& option);

}  // namespace vkphong::app
