// A batch's --manifest file (CLI.md, "Additions"), appended to one line per finished
// frame, each flushed: a kill after a line leaves it whole.
#pragma once

#include "render_options.h"

#include "batch/manifest.h"

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <set>

namespace vkphong::app {

class ManifestFile {
public:
    // No manifest when `path` is empty. Otherwise checks it is not one of the command's
    // inputs, drops a last line cut short by a kill, and opens it for appending. With
    // `resuming` (--skip-existing) the frames it already lists are not listed again.
    ManifestFile(const std::filesystem::path& path, const RenderOptions& options, bool resuming);
    ~ManifestFile();
    ManifestFile(const ManifestFile&) = delete;
    ManifestFile& operator=(const ManifestFile&) = delete;

    // Whether frame `index` is still to be listed.
    bool wanted(std::size_t index) const { return file_ && !listed_.count(index); }
    // Appends the entry if it is wanted; throws io::WriteError if it cannot.
    void append(const batch::ManifestEntry& entry);

private:
    std::FILE* file_ = nullptr;
    std::filesystem::path path_;
    std::set<std::size_t> listed_;  // already in the file (from an earlier run), or written
};

}  // namespace vkphong::app
