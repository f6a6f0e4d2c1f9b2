#include "gpu/pipeline_cache.h"

#include "gpu/pipeline_cache_file.h"

#include "io/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

namespace vkphong::gpu {
namespace {

// Larger than any driver's cache of one renderer's pipelines; a larger file is not read.
constexpr off_t kMaxFileBytes = off_t(256) << 20;

// The whole file if it is a regular one of a sane size; else nothing. O_NONBLOCK: a FIFO
// put in the file's place must not hang the command (it is then refused by fstat).
std::vector<uint8_t> readCacheFile(const std::filesystem::path& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) return {};
    struct stat st {};
    std::vector<uint8_t> bytes;
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size <= kMaxFileBytes) {
        bytes.resize(std::size_t(st.st_size));
        std::size_t done = 0;
        while (done < bytes.size()) {
            const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) break;
            done += std::size_t(n);
        }
        bytes.resize(done);
    }
    ::close(fd);
    return bytes;
}

UniquePipelineCache makeCache(VkDevice device, std::span<const uint8_t> data) {
    VkPipelineCacheCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    info.initialDataSize = data.size();
    info.pInitialData = data.data();
    VkPipelineCache cache = VK_NULL_HANDLE;
    if (vkCreatePipelineCache(device, &info, nullptr, &cache) != VK_SUCCESS) return {};
    return UniquePipelineCache(device, cache);
}

// The driver's data, or nothing if it cannot give it.
std::optional<std::vector<uint8_t>> driverData(VkDevice device, VkPipelineCache cache) {
    std::size_t size = 0;
    if (vkGetPipelineCacheData(device, cache, &size, nullptr) != VK_SUCCESS) return std::nullopt;
    std::vector<uint8_t> data(size);
    // VK_INCOMPLETE (the cache grew in between, another thread building) is not written.
    if (vkGetPipelineCacheData(device, cache, &size, data.data()) != VK_SUCCESS) return std::nullopt;
    data.resize(size);
    return data;
}

// Only a regular file or a new path is replaced: io::OutputFile would write through a
// FIFO or a device put there, and block on a FIFO with no reader.
bool replaceable(const std::filesystem::path& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 ? S_ISREG(st.st_mode) : errno == ENOENT;
}

}  // namespace

PipelineCache::PipelineCache(const Device& device, std::optional<std::filesystem::path> file)
    : device_(device.get()), file_(std::move(file)) {
    if (file_) {
        const std::vector<uint8_t> bytes = readCacheFile(*file_);
        if (const auto data = driverDataIn(bytes, device.properties())) read_.assign(data->begin(), data->end());
    }
    if (!read_.empty()) {
        cache_ = makeCache(device_, read_);
        loaded_ = bool(cache_);
    }
    if (!cache_) {
        read_.clear();
        cache_ = makeCache(device_, {});
    }
}

bool PipelineCache::save() const {
    if (!file_ || !cache_) return false;
    const std::optional<std::vector<uint8_t>> data = driverData(device_, cache_.get());
    if (!data || data->empty() || *data == read_) return false;
    std::error_code ignored;
    std::filesystem::create_directories(file_->parent_path(), ignored);
    if (!replaceable(*file_)) return false;
    try {
        io::OutputFile(*file_).write(pipelineCacheFileBytes(*data));
    } catch (const std::exception&) {
        return false;  // an unwritable folder or a full disk: the next run compiles again
    }
    return true;
}

}  // namespace vkphong::gpu
