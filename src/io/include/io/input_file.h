// Reading an input file (scene, mesh, model, image, shader) whole, safely: it must be a
// regular file no larger than the input limit, both checked before a byte is read, so
// /dev/zero, a FIFO or a folder is refused instead of read until memory runs out.
// Every file checked or read is recorded as an input of the command (input_record.h)
// and, under --confine, must lie inside the fence (confine.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <sys/types.h>

namespace vkphong::io {

// The file is missing, not a regular file, too large or unreadable. The message names
// the path as given: "meshes/arm.obj: not a regular file (a character device)".
class InputFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Default limit on one input file: 1 GiB. VKPHONG_MAX_INPUT_BYTES overrides it.
constexpr std::uint64_t kDefaultInputLimit = std::uint64_t(1) << 30;

// The limit in force: VKPHONG_MAX_INPUT_BYTES (a positive integer) or the default.
// A malformed value is an InputFileError, not silently the default.
std::uint64_t inputSizeLimit();

// What a file that is not a regular one is, for messages: "a FIFO", "a folder".
std::string kindOf(mode_t mode);

// Throws InputFileError unless `path` names a regular file (symlinks followed) within
// inputSizeLimit().
void checkInputFile(const std::filesystem::path& path);

// The file's bytes, after checkInputFile. The size is checked again on the open file,
// and reading stops past the limit, so a file that grows while read is refused too.
std::string readInputFile(const std::filesystem::path& path);

// The same checks and reads, each piece of the file given to `take` as read (with the
// file's size when opened) instead of kept: a hash of a large file in 64 KiB of memory.
void readInputFileInPieces(const std::filesystem::path& path,
                           const std::function<void(std::string_view piece, std::uint64_t size)>& take);

}  // namespace vkphong::io
