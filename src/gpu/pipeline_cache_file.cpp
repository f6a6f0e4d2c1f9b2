#include "gpu/pipeline_cache_file.h"

#include "io/sha256.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace vkphong::gpu {
namespace {

constexpr std::string_view kMagic = "vkphong-plcache1";
constexpr std::size_t kSizeAt = 16, kHashAt = 24, kDataAt = 88, kHashSize = 64;
// VkPipelineCacheHeaderVersionOne: headerSize, headerVersion, vendorID, deviceID (4 bytes
// each), then pipelineCacheUUID.
constexpr std::size_t kVulkanHeaderSize = 16 + VK_UUID_SIZE;

uint64_t readLittleEndian(std::span<const uint8_t> bytes, std::size_t at, std::size_t count) {
    uint64_t value = 0;
    for (std::size_t i = 0; i < count; ++i) value |= uint64_t(bytes[at + i]) << (8 * i);
    return value;
}

std::string hashOf(std::span<const uint8_t> data) {
    return io::sha256Hex({reinterpret_cast<const char*>(data.data()), data.size()});
}

std::string hex(uint64_t value, int digits) {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string text(std::size_t(digits), '0');
    for (int i = digits - 1; i >= 0; --i, value >>= 4) text[std::size_t(i)] = kHex[value & 15];
    return text;
}

bool headerMatches(std::span<const uint8_t> data, const VkPhysicalDeviceProperties& device) {
    if (data.size() < kVulkanHeaderSize) return false;
    const uint64_t headerSize = readLittleEndian(data, 0, 4);
    return headerSize >= kVulkanHeaderSize && headerSize <= data.size() &&
           readLittleEndian(data, 4, 4) == VK_PIPELINE_CACHE_HEADER_VERSION_ONE &&
           readLittleEndian(data, 8, 4) == device.vendorID && readLittleEndian(data, 12, 4) == device.deviceID &&
           std::equal(device.pipelineCacheUUID, device.pipelineCacheUUID + VK_UUID_SIZE, data.begin() + 16);
}

}  // namespace

CacheEnvironment cacheEnvironment() {
    return {std::getenv("VKPHONG_PIPELINE_CACHE"), std::getenv("XDG_CACHE_HOME"), std::getenv("HOME")};
}

std::optional<std::filesystem::path> pipelineCacheFolder(const CacheEnvironment& environment) {
    if (environment.disable && std::strcmp(environment.disable, "0") == 0) return std::nullopt;
    const std::filesystem::path cacheHome = environment.cacheHome ? environment.cacheHome : "";
    if (cacheHome.is_absolute()) return cacheHome / "vkphong";
    const std::filesystem::path home = environment.home ? environment.home : "";
    if (home.is_absolute()) return home / ".cache" / "vkphong";
    return std::nullopt;
}

std::string pipelineCacheFileName(const VkPhysicalDeviceProperties& device, std::string_view shaderHash) {
    std::string uuid;
    for (const uint8_t byte : device.pipelineCacheUUID) uuid += hex(byte, 2);
    return "pipelines-" + hex(device.vendorID, 8) + "-" + hex(device.deviceID, 8) + "-" +
           hex(device.driverVersion, 8) + "-" + uuid + "-" + std::string(shaderHash.substr(0, 16)) + ".bin";
}

std::vector<uint8_t> pipelineCacheFileBytes(std::span<const uint8_t> data) {
    std::vector<uint8_t> file(kMagic.begin(), kMagic.end());
    for (std::size_t i = 0; i < 8; ++i) file.push_back(uint8_t(uint64_t(data.size()) >> (8 * i)));
    const std::string hash = hashOf(data);
    file.insert(file.end(), hash.begin(), hash.end());
    file.insert(file.end(), data.begin(), data.end());
    return file;
}

std::optional<std::span<const uint8_t>> driverDataIn(std::span<const uint8_t> file,
                                                     const VkPhysicalDeviceProperties& device) {
    if (file.size() < kDataAt || !std::equal(kMagic.begin(), kMagic.end(), file.begin())) return std::nullopt;
    const std::span<const uint8_t> data = file.subspan(kDataAt);
    if (readLittleEndian(file, kSizeAt, 8) != data.size()) return std::nullopt;
    const std::string hash = hashOf(data);
    if (!std::equal(hash.begin(), hash.end(), file.begin() + kHashAt, file.begin() + kHashAt + kHashSize))
        return std::nullopt;
    if (!headerMatches(data, device)) return std::nullopt;
    return data;
}

}  // namespace vkphong::gpu
