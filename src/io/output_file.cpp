#include "io/output_file.h"

#include "io/input_record.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <string_view>
#include <sys/stat.h>
#include <unistd.h>

namespace vkphong::io {
namespace fs = std::filesystem;
namespace {

constexpr int kMaxSymlinkHops = 40;  // Linux's own limit (ELOOP)

// Writes all of `bytes` to `fd`, through partial writes and signals; false with errno set.
bool writeAll(int fd, std::span<const std::uint8_t> bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return false;
        done += std::size_t(n);
    }
    return true;
}

std::string errnoText() { return std::strerror(errno); }

// The old file's permissions, or a new file's (0666 less the umask): mkstemp's 0600
// would otherwise make every capture private.
mode_t modeFor(const fs::path& target) {
    struct stat old {};
    if (::stat(target.c_str(), &old) == 0) return old.st_mode & 07777;
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return 0666 & ~mask;
}

constexpr std::string_view kTemporarySuffix = ".tmp-XXXXXX";

// The target's name as far as ".NAME.tmp-XXXXXX" fits NAME_MAX: a legal 255-byte
// name must not make the temporary one too long to create.
std::string temporaryStem(std::string name) {
    name.resize(std::min(name.size(), std::size_t(NAME_MAX) - 1 - kTemporarySuffix.size()));
    return name;
}

fs::path folderOf(const fs::path& file) {
    const fs::path parent = file.parent_path();
    return parent.empty() ? fs::path(".") : parent;
}

}  // namespace

fs::path followSymlinks(const fs::path& path) {
    fs::path p = path;
    for (int hop = 0; hop < kMaxSymlinkHops; ++hop) {
        std::error_code ec;
        if (!fs::is_symlink(fs::symlink_status(p, ec))) return p;
        const fs::path next = fs::read_symlink(p, ec);
        if (ec) return p;
        p = next.is_absolute() ? next : p.parent_path() / next;
    }
    throw WriteError(path.string() + ": cannot write: too many levels of symbolic links");
}

OutputFile::OutputFile(fs::path given) : given_(std::move(given)) {
    if (given_ == "-") {
        kind_ = Kind::Stdout;
        if (::isatty(STDOUT_FILENO))
            throw OutputUsageError("-o -: standard output is a terminal; redirect it to a file or a pipe");
        return;
    }
    if (given_.empty()) throw OutputUsageError("the output path is empty");
    target_ = followSymlinks(given_);
    struct stat st {};
    if (::stat(target_.c_str(), &st) == 0) {
        if (S_ISDIR(st.st_mode)) throw OutputUsageError(given_.string() + ": is a folder, not a file");
        if (S_ISBLK(st.st_mode))
            throw OutputUsageError(given_.string() + ": is a block device; refusing to write an image over it");
        if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode)) {
            kind_ = Kind::Stream;
            if (::access(target_.c_str(), W_OK) != 0) fail(errnoText());
            return;
        }
    } else if (errno != ENOENT) {
        fail(errnoText());
    }
    const fs::path folder = folderOf(target_);
    struct stat dir {};
    if (::stat(folder.c_str(), &dir) != 0) fail("folder " + folder.string() + ": " + errnoText());
    if (!S_ISDIR(dir.st_mode)) fail(folder.string() + " is not a folder");
    if (::access(folder.c_str(), W_OK | X_OK) != 0) fail("folder " + folder.string() + ": " + errnoText());
}

void OutputFile::write(std::span<const std::uint8_t> bytes) const {
    refuseInputs();
    if (kind_ == Kind::Replace) writeReplacing(bytes);
    else writeStream(bytes);
}

// Only a regular file can be an input (input_file.h): a device or FIFO never is.
void OutputFile::refuseInputs() const {
    if (kind_ == Kind::Replace) refuseOverwritingInput(given_);
}

void OutputFile::fail(const std::string& what) const {
    throw WriteError((kind_ == Kind::Stdout ? std::string("standard output") : given_.string()) +
                     ": cannot write: " + what);
}

// Straight through: no temporary file, no rename, so a device node or a FIFO stays one.
void OutputFile::writeStream(std::span<const std::uint8_t> bytes) const {
    if (kind_ == Kind::Stdout) {
        if (!writeAll(STDOUT_FILENO, bytes)) fail(errnoText());
        return;
    }
    const int fd = ::open(target_.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) fail(errnoText());
    const bool written = writeAll(fd, bytes);
    const int writeErrno = errno;
    const bool closed = ::close(fd) == 0;
    if (!written) errno = writeErrno;
    if (!written || !closed) fail(errnoText());
}

// A unique temporary file in the target's folder (so rename() cannot cross file
// systems), given the old file's permissions, filled and renamed over it. No fsync: the
// rename makes the replacement atomic, and a capture should not wait for the disk.
void OutputFile::writeReplacing(std::span<const std::uint8_t> bytes) const {
    std::string name(1, '.');  // not "." + name + ...: GCC 12 warns falsely (-Wrestrict) on that
    name.append(temporaryStem(target_.filename().string())).append(kTemporarySuffix);
    std::string temporary = (folderOf(target_) / name).string();
    const int fd = ::mkstemp(temporary.data());
    if (fd < 0) fail(errnoText());
    const bool written = ::fchmod(fd, modeFor(target_)) == 0 && writeAll(fd, bytes);
    const int writeErrno = errno;
    const bool closed = ::close(fd) == 0;
    if (!written || !closed || ::rename(temporary.c_str(), target_.c_str()) != 0) {
        const int error = !written ? writeErrno : errno;
        ::unlink(temporary.c_str());
        errno = error;
        fail(errnoText());
    }
}

}  // namespace vkphong::io
