// The version text `--version` prints and PNGs carry as their Software chunk.
#pragma once

namespace vkphong::capture {

// "vkphong 0.2.0 (git COMMIT)", generated at build time by cmake/Version.cmake.
extern const char* const kVersion;

}  // namespace vkphong::capture
