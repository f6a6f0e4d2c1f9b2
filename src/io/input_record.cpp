#include "io/input_record.h"

#include "io/output_file.h"

#include <map>
#include <mutex>
#include <sys/stat.h>
#include <utility>

namespace vkphong::io {
namespace {

using FileId = std::pair<dev_t, ino_t>;

// By file, for links; by resolved path, for an input replaced on disk since it was read
// (an editor saves by rename). Both give the name the input was read by.
struct Record {
    std::mutex mutex;  // readers on the hashing thread, writers on the encoder threads
    std::map<FileId, std::filesystem::path> byFile;
    std::map<std::filesystem::path, std::filesystem::path> byPath;
};

Record& record() {
    static Record instance;
    return instance;
}

thread_local int ownOutputScopes = 0;

std::optional<FileId> fileIdOf(const std::filesystem::path& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return std::nullopt;
    return FileId{st.st_dev, st.st_ino};
}

std::filesystem::path resolved(const std::filesystem::path& path) {
    std::error_code ec;
    std::filesystem::path full = std::filesystem::weakly_canonical(path, ec);
    return ec ? path : full;
}

}  // namespace

void recordInput(dev_t device, ino_t inode, const std::filesystem::path& path) {
    if (OwnOutputReads::active()) return;
    const std::filesystem::path full = resolved(path);
    Record& r = record();
    const std::lock_guard lock(r.mutex);
    r.byFile.insert_or_assign(FileId{device, inode}, path);  // the inode may be a deleted input's
    r.byPath.try_emplace(full, path);
}

void declareInput(const std::filesystem::path& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode)) recordInput(st.st_dev, st.st_ino, path);
}

std::optional<std::filesystem::path> recordedInputAt(const std::filesystem::path& path) {
    const std::filesystem::path full = resolved(path);
    const std::optional<FileId> id = fileIdOf(path);
    Record& r = record();
    const std::lock_guard lock(r.mutex);
    if (const auto found = r.byPath.find(full); found != r.byPath.end()) return found->second;
    if (!id) return std::nullopt;  // a new file is no input
    const auto found = r.byFile.find(*id);
    if (found == r.byFile.end()) return std::nullopt;
    // An input deleted since frees its inode for a new file, which is no input.
    if (fileIdOf(found->second) == id) return found->second;
    r.byFile.erase(found);
    return std::nullopt;
}

void refuseOverwritingInput(const std::filesystem::path& output) {
    if (const auto input = recordedInputAt(output))
        throw OutputUsageError(output.string() + ": is an input of this command (" + input->string() +
                               "); refusing to write over it");
}

OwnOutputReads::OwnOutputReads() { ++ownOutputScopes; }
OwnOutputReads::~OwnOutputReads() { --ownOutputScopes; }
bool OwnOutputReads::active() { return ownOutputScopes > 0; }

}  // namespace vkphong::io
