// A VkPipelineCache kept in a file between runs (format, folder and name:
// pipeline_cache_file.h): read when it is made, written when asked, once the pipelines are
// built. Every problem with the file (missing, unreadable, damaged, truncated, another
// driver's, a folder that cannot be made or written) is ignored in silence: the cache
// only saves a driver's compile time, so it never fails a command or changes an image.
#pragma once

#include "gpu/device.h"
#include "gpu/handle.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

namespace vkphong::gpu {

class PipelineCache {
public:
    // `file`: none keeps the cache in memory only, never read or written.
    PipelineCache(const Device& device, std::optional<std::filesystem::path> file);

    // VK_NULL_HANDLE if the driver could not make one: pipelines are then built without.
    VkPipelineCache get() const { return cache_.get(); }
    // Whether the file's data was valid and handed to the driver.
    bool loaded() const { return loaded_; }

    // Writes the driver's data to the file, atomically (io::OutputFile), unless it is the
    // data the file already holds; whether it wrote.
    bool save() const;

private:
    VkDevice device_;
    std::optional<std::filesystem::path> file_;
    std::vector<uint8_t> read_;  // the driver data the file held, if valid
    UniquePipelineCache cache_;
    bool loaded_ = false;
};

}  // namespace vkphong::gpu
