// The output path of a command, checked before any work: writable (io::OutputFile) and
// not one of the command's own inputs, which writing would destroy. The inputs are the
// files the command has read so far (io/input_record.h) and those given here; once it
// has read the rest (scene, imports, shaders) it calls OutputFile::refuseInputs again.
#pragma once

#include "capture/field_text.h"
#include "capture/render_options.h"

#include "io/output_file.h"

#include <initializer_list>

namespace vkphong::capture {

// Throws io::WriteError / io::OutputUsageError: the latter when `path` is the scene or
// a shader of `options`, or a file read so far.
io::OutputFile checkedOutput(const std::filesystem::path& path, const RenderOptions& options);

// The same for any command, with `inputs` (empty ones are skipped) declared first.
io::OutputFile checkedOutput(const std::filesystem::path& path, std::initializer_list<std::filesystem::path> inputs);

// An output that is read back (a batch's --manifest, to resume) must be a regular file
// or a new path: a FIFO would block the run, a device or folder cannot be one. UsageError
// naming `field` otherwise.
void checkReadableOutput(const std::filesystem::path& path, Field field);

}  // namespace vkphong::capture
