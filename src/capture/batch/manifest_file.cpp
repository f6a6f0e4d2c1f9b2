#include "batch/manifest_file.h"

#include "capture/output_check.h"

#include "io/input_file.h"
#include "io/input_record.h"
#include "io/output_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

namespace vkphong::capture {
namespace {

// A process killed while appending can leave its last line cut short; the lines
// appended now start after the last whole one. Only a file that does not end in a
// newline is read whole.
void dropTornLine(const std::filesystem::path& path) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error) || std::filesystem::file_size(path, error) == 0) return;
    std::ifstream in(path, std::ios::binary);
    char last = '\n';
    in.seekg(-1, std::ios::end);
    in.get(last);
    if (last == '\n') return;
    const std::string text = io::readInputFile(path);
    const std::size_t newline = text.rfind('\n');
    std::filesystem::resize_file(path, newline == std::string::npos ? 0 : newline + 1);
}

}  // namespace

ManifestFile::ManifestFile(const std::filesystem::path& path, const RenderOptions& options, bool resuming) {
    if (path.empty()) return;
    checkedOutput(path, options);  // not the scene, --params or a shader
    const io::OwnOutputReads ownFile;  // read back below: not an input
    if (resuming) lines_ = batch::manifestLines(path);
    for (const batch::ListedLine& line : lines_) {
        listed_.insert(line.index);
        sha256_.emplace(line.index, line.sha256);
    }
    dropTornLine(path);
    path_ = path;
    openForAppending();
}

void ManifestFile::openForAppending() {
    file_ = std::fopen(path_.c_str(), "a");
    if (!file_) throw io::WriteError(path_.string() + ": cannot open the manifest for appending: " + std::strerror(errno));
}

std::vector<std::string> ManifestFile::listedSha256(std::size_t index) const {
    std::vector<std::string> sha256;
    for (auto [at, end] = sha256_.equal_range(index); at != end; ++at) sha256.push_back(at->second);
    return sha256;
}

void ManifestFile::dropLines(const std::function<bool(const batch::ListedLine&)>& stale) {
    if (!file_) return;
    std::string kept;
    std::set<std::size_t> listed;
    bool dropped = false;
    for (const batch::ListedLine& line : lines_) {
        if (stale(line)) {
            dropped = true;
            continue;
        }
        kept.append(line.text).append("\n");
        listed.insert(line.index);
    }
    if (!dropped) return;
    // A new file renamed over the old: a kill leaves the old manifest or the new, whole.
    std::fclose(file_);
    file_ = nullptr;
    io::OutputFile(path_).write(std::span(reinterpret_cast<const uint8_t*>(kept.data()), kept.size()));
    listed_ = std::move(listed);
    openForAppending();
}

ManifestFile::~ManifestFile() {
    if (file_) std::fclose(file_);
}

void ManifestFile::append(const batch::ManifestEntry& entry) {
    if (!wanted(entry.index)) return;
    const std::string line = batch::manifestLine(entry) + "\n";
    if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0)
        throw io::WriteError(path_.string() + ": cannot append to the manifest: " + std::strerror(errno));
    listed_.insert(entry.index);
}

}  // namespace vkphong::capture
