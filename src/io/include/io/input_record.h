// The files this process has read as inputs, so that no output of the same command is
// written over one of them (docs/limits.md, "Outputs: nothing is destroyed"). Files
// are told apart by device and inode, so a symlink or a hard link to an input is that
// input too. Every read through input_file.h records its file; the record is shared by
// all threads and kept for the life of the process (the viewer reloads and reads more).
#pragma once

#include <filesystem>
#include <optional>
#include <sys/types.h>

namespace vkphong::io {

// Records the file (`device`, `inode`) as the input `path`, the name it was read by.
// Inside an OwnOutputReads scope nothing is recorded.
void recordInput(dev_t device, ino_t inode, const std::filesystem::path& path);

// An input read only later (--ref after rendering, compare's A and B): recorded now if
// it exists, so an output over it is refused before the work. A missing one is left to
// its reader to report.
void declareInput(const std::filesystem::path& path);

// The recorded input that `path` (symlinks followed) is, if it is one.
std::optional<std::filesystem::path> recordedInputAt(const std::filesystem::path& path);

// Throws OutputUsageError "OUTPUT: is an input of this command (INPUT); refusing to
// write over it" when `output` is a recorded input.
void refuseOverwritingInput(const std::filesystem::path& output);

// While one lives on this thread, the files read are the command's own outputs read
// back (a batch's manifest and frames when it resumes): neither recorded as inputs nor
// fenced by --confine, since outputs may lie anywhere the user chose.
class OwnOutputReads {
public:
    OwnOutputReads();
    ~OwnOutputReads();
    OwnOutputReads(const OwnOutputReads&) = delete;
    OwnOutputReads& operator=(const OwnOutputReads&) = delete;

    // Whether the current thread is inside such a scope.
    static bool active();
};

}  // namespace vkphong::io
