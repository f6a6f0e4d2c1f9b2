#include "viewer/file_watch.h"

namespace vkphong::viewer {
namespace {

std::filesystem::file_time_type mtime(const std::filesystem::path& file) {
    std::error_code error;
    const auto time = std::filesystem::last_write_time(file, error);
    return error ? std::filesystem::file_time_type::min() : time;
}

}  // namespace

FileWatch::FileWatch(std::vector<std::filesystem::path> files, std::chrono::milliseconds interval)
    : interval_(interval) {
    watch(std::move(files));
}

void FileWatch::watch(std::vector<std::filesystem::path> files) {
    files_ = std::move(files);
    times_.clear();
    for (const auto& f : files_) times_.push_back(mtime(f));
}

bool FileWatch::changed() {
    const auto now = std::chrono::steady_clock::now();
    if (now - lastPoll_ < interval_) return false;
    lastPoll_ = now;
    bool any = false;
    for (std::size_t i = 0; i < files_.size(); ++i) {
        const auto time = mtime(files_[i]);
        if (time == std::filesystem::file_time_type::min() || time == times_[i]) continue;
        times_[i] = time;
        any = true;
    }
    return any;
}

}  // namespace vkphong::viewer
