// The version text `--version` prints and PNGs carry as their Software chunk.
#pragma once

namespace vkphong::app {

// "vkphong 0.2.0 (git COMMIT)", generated at build time by cmake/Version.cmake (still in
// vkphong::app, the namespace that file writes).
extern const char* const kVersion;

}  // namespace vkphong::app
