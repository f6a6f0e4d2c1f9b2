#include "io/input_file.h"

#include "io/byte_limit.h"
#include "io/confine.h"
#include "io/huge_pages.h"
#include "io/input_record.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace vkphong::io {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
    throw InputFileError(path.string() + ": " + what);
}

void checkStat(const std::filesystem::path& path, const struct stat& st) {
    if (!S_ISREG(st.st_mode)) fail(path, "not a regular file (" + kindOf(st.st_mode) + ")");
    const std::uint64_t limit = inputSizeLimit();
    if (std::uint64_t(st.st_size) > limit)
        fail(path, bytesText(std::uint64_t(st.st_size)) + " is over the input size limit of " + bytesText(limit) +
                       " (set VKPHONG_MAX_INPUT_BYTES to raise it)");
}

// Whether this read is fenced: inputs are confined, and this is not the command's own
// output read back.
bool fenced() { return inputsConfined() && !OwnOutputReads::active(); }

// What is opened for `path`: when fenced, the file it resolves to, checked.
std::filesystem::path fileToOpen(const std::filesystem::path& path) { return fenced() ? confinedPath(path) : path; }

// `file` (fileToOpen of `path`) checked and recorded as the input `path`.
void checkInputFileAt(const std::filesystem::path& path, const std::filesystem::path& file) {
    struct stat st {};
    if (::stat(file.c_str(), &st) != 0) fail(path, std::strerror(errno));
    checkStat(path, st);
    recordInput(st.st_dev, st.st_ino, path);
}

// Closes the descriptor on every path out of readInputFile.
struct FdGuard {
    int fd;
    ~FdGuard() { ::close(fd); }
};

}  // namespace

std::string kindOf(mode_t mode) {
    if (S_ISDIR(mode)) return "a folder";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a file";
}

std::uint64_t inputSizeLimit() {
    return byteLimitFromEnvironment("VKPHONG_MAX_INPUT_BYTES", kDefaultInputLimit, [](const std::string& text) {
        throw InputFileError("VKPHONG_MAX_INPUT_BYTES: expected a positive integer (bytes), got \"" + text + "\"");
    });
}

void checkInputFile(const std::filesystem::path& path) { checkInputFileAt(path, fileToOpen(path)); }

std::string readInputFile(const std::filesystem::path& path) {
    std::string bytes;
    readInputFileInPieces(path, [&bytes](std::string_view piece, std::uint64_t size) {
        if (bytes.empty()) {
            bytes.reserve(std::size_t(size));  // one allocation, not doublings
            adviseHugePages(bytes.data(), bytes.capacity());
        }
        bytes.append(piece);
    });
    return bytes;
}

void readInputFileInPieces(const std::filesystem::path& path,
                           const std::function<void(std::string_view, std::uint64_t)>& take) {
    const std::filesystem::path file = fileToOpen(path);
    checkInputFileAt(path, file);  // before open(): opening a FIFO would block
    // A confined file is opened by its resolved name: a symlink put there since is refused.
    const int noFollow = fenced() ? O_NOFOLLOW : 0;
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | noFollow);
    if (fd < 0) fail(path, std::strerror(errno));
    const FdGuard guard{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0) fail(path, std::strerror(errno));
    checkStat(path, st);  // the path may have been swapped between stat() and open()
    recordInput(st.st_dev, st.st_ino, path);

    const std::uint64_t limit = inputSizeLimit();
    std::uint64_t read = 0;
    char buffer[1 << 16];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) fail(path, std::strerror(errno));
        if (n == 0) break;
        read += std::uint64_t(n);
        if (read > limit) fail(path, "grew past the input size limit of " + bytesText(limit) + " while read");
        take(std::string_view(buffer, std::size_t(n)), std::uint64_t(st.st_size));
    }
}

}  // namespace vkphong::io
