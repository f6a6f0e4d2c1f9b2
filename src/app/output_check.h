// The output path of a command, checked before any work: writable (io::OutputFile) and
// not one of the command's own inputs, which writing would destroy.
#pragma once

#include "render_options.h"

#include "io/output_file.h"

namespace vkphong::app {

// Throws io::WriteError / io::OutputUsageError, or UsageError when `path` is the scene
// or a shader of `options`.
io::OutputFile checkedOutput(const std::filesystem::path& path, const RenderOptions& options);

}  // namespace vkphong::app
