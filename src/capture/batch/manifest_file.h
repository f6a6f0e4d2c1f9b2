// A batch's --manifest file (docs/cli.md, "Additions"), appended to one line per finished
// frame, each flushed: a kill after a line leaves it whole.
#pragma once

#include "capture/render_options.h"

#include "capture/batch/manifest.h"

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace vkphong::capture {

class ManifestFile {
public:
    // No manifest when `path` is empty. Otherwise checks it is not one of the command's
    // inputs, drops a last line cut short by a kill, and opens it for appending. With
    // `resuming` (--skip-existing) the frames it already lists are not listed again.
    ManifestFile(const std::filesystem::path& path, const RenderOptions& options, bool resuming);
    ~ManifestFile();
    ManifestFile(const ManifestFile&) = delete;
    ManifestFile& operator=(const ManifestFile&) = delete;

    // --skip-existing: the sha256 of each line listing frame `index` (a rerun without
    // --skip-existing lists frames again); none when it is unlisted.
    std::vector<std::string> listedSha256(std::size_t index) const;
    // --skip-existing, before the first frame: the manifest without the lines `stale`
    // picks (frames about to be rendered again, lines whose sha256 is not the file's),
    // written to a new file renamed over the old, so it describes the files on disk.
    // Unchanged when it picks none.
    void dropLines(const std::function<bool(const batch::ListedLine&)>& stale);

    // Whether frame `index` is still to be listed.
    bool wanted(std::size_t index) const { return file_ && !listed_.count(index); }
    // Appends the entry if it is wanted; throws io::WriteError if it cannot.
    void append(const batch::ManifestEntry& entry);

private:
    void openForAppending();

    std::FILE* file_ = nullptr;
    std::filesystem::path path_;
    std::vector<batch::ListedLine> lines_;  // --skip-existing: the earlier runs' lines
    std::multimap<std::size_t, std::string> sha256_;  // of lines_, by index
    std::set<std::size_t> listed_;         // already in the file (from an earlier run), or written
};

}  // namespace vkphong::capture
