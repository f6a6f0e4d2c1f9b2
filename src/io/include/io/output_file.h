// Writing an output file (a PNG, a screenshot) without harming what the path names:
// a regular file or a new path is replaced atomically (temporary file, then rename);
// a symlink is followed and the file it names is replaced while the link stays a link;
// a character device or FIFO (/dev/null, /dev/full, a pipe) is written straight through;
// "-" is standard output. Everything that can be checked is checked when the target is
// made, before the caller spends time rendering, and every message names the path as
// the user gave it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>

namespace vkphong::io {

// The output cannot be written: exit status 1 (docs/cli.md, "file not writable").
class WriteError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The output is refused as given (a block device, a folder, a terminal): exit status 2.
class OutputUsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class OutputFile {
public:
    enum class Kind { Replace, Stream, Stdout };

    // Resolves `given` and checks it: for Replace, that its folder exists and is
    // writable; for Stream, that it can be opened for writing (a FIFO is opened only by
    // write(): opening one blocks until a reader comes).
    explicit OutputFile(std::filesystem::path given);

    // Writes all of `bytes`. On failure nothing is left at the path: the temporary file
    // is removed and the old file, if any, is untouched. Refuses, as refuseInputs does,
    // a target that has become an input since (the viewer reloads and reads new files).
    void write(std::span<const std::uint8_t> bytes) const;

    // OutputUsageError when the target is a file this command has read or declared as an
    // input (input_record.h). Called once the inputs are read, before the work.
    void refuseInputs() const;

    Kind kind() const { return kind_; }
    const std::filesystem::path& given() const { return given_; }
    // The file written: `given` with its symlinks followed.
    const std::filesystem::path& target() const { return target_; }

private:
    void writeReplacing(std::span<const std::uint8_t> bytes) const;
    void writeStream(std::span<const std::uint8_t> bytes) const;
    [[noreturn]] void fail(const std::string& what) const;

    std::filesystem::path given_, target_;
    Kind kind_ = Kind::Replace;
};

// Follows `path` through symlinks (relative ones against their link's folder) to the
// path that is not a link: it may not exist yet (a dangling link names a new file).
std::filesystem::path followSymlinks(const std::filesystem::path& path);

}  // namespace vkphong::io
