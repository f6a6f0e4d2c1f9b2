// Notices when files change, by polling their modification times (cheap: one stat
// per file, at most every `interval`). An editor that saves by writing a temporary
// file and renaming it over the original changes the mtime just the same.
#pragma once

#include <chrono>
#include <filesystem>
#include <vector>

namespace vkphong::viewer {

class FileWatch {
public:
    explicit FileWatch(std::vector<std::filesystem::path> files,
                       std::chrono::milliseconds interval = std::chrono::milliseconds(250));
    // True once for each change since the last call (a missing file counts as
    // unchanged until it reappears).
    bool changed();
    void watch(std::vector<std::filesystem::path> files);  // replace the list

private:
    std::vector<std::filesystem::path> files_;
    std::vector<std::filesystem::file_time_type> times_;
    std::chrono::milliseconds interval_;
    std::chrono::steady_clock::time_point lastPoll_{};
};

}  // namespace vkphong::viewer
