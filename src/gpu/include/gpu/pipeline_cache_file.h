// The bytes of the pipeline cache file (pipeline_cache.h): a driver's VkPipelineCache
// data behind a header of ours, its size and SHA-256, so that a truncated or damaged file
// is known before any driver sees it (drivers check the Vulkan header, not what follows).
// Where the file lives and what its name is made of are here too: pure functions, no
// device, so every rule is tested without one.
//
//   offset 0   16 bytes  "vkphong-plcache1" (the format; a new one gets a new magic)
//   offset 16   8 bytes  the data's size, least significant byte first
//   offset 24  64 bytes  the data's SHA-256, lowercase hex
//   offset 88            the data, as vkGetPipelineCacheData gave it
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>
#include <vulkan/vulkan.h>

namespace vkphong::gpu {

// The environment the cache folder is chosen from (values as getenv gives them).
struct CacheEnvironment {
    const char* disable = nullptr;    // VKPHONG_PIPELINE_CACHE: "0" turns the cache off
    const char* cacheHome = nullptr;  // XDG_CACHE_HOME
    const char* home = nullptr;       // HOME
};
CacheEnvironment cacheEnvironment();  // this process's

// $XDG_CACHE_HOME/vkphong, or $HOME/.cache/vkphong when XDG_CACHE_HOME is unset, empty or
// relative (the XDG base directory rules: a relative value is ignored). None when the
// cache is turned off or neither names a folder.
std::optional<std::filesystem::path> pipelineCacheFolder(const CacheEnvironment& environment);

// "pipelines-VENDOR-DEVICE-DRIVER-UUID-SHADERS.bin": the device's vendorID, deviceID and
// driverVersion (8 hex digits each), its pipelineCacheUUID (32) and the first 16 hex digits of
// `shaderHash`, so another driver, device or set of shaders never reads this one's file.
std::string pipelineCacheFileName(const VkPhysicalDeviceProperties& device, std::string_view shaderHash);

// The file's bytes for the driver's `data`.
std::vector<uint8_t> pipelineCacheFileBytes(std::span<const uint8_t> data);

// The driver's data in `file` if the file is whole (magic, size and SHA-256 match) and the
// data's header is the one the Vulkan specification defines (VkPipelineCacheHeaderVersionOne,
// least significant byte first: header size at least 32, version ONE) for `device`'s
// vendorID, deviceID and pipelineCacheUUID. Anything else: none, and the file is ignored.
std::optional<std::span<const uint8_t>> driverDataIn(std::span<const uint8_t> file,
                                                     const VkPhysicalDeviceProperties& device);

}  // namespace vkphong::gpu
