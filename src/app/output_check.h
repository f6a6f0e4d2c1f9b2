// The output path of a command, checked before any work: writable (io::OutputFile) and
// not one of the command's own inputs, which writing would destroy.
#pragma once

#include "render_options.h"

#include "io/output_file.h"

#include <initializer_list>

namespace vkphong::app {

// Throws io::WriteError / io::OutputUsageError, or UsageError when `path` is the scene
// or a shader of `options`.
io::OutputFile checkedOutput(const std::filesystem::path& path, const RenderOptions& options);

// The same for any command: UsageError when `path` names one of `inputs` (empty ones
// are skipped).
io::OutputFile checkedOutput(const std::filesystem::path& path, std::initializer_list<std::filesystem::path> inputs);

}  // namespace vkphong::app
