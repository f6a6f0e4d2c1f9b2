// The pipeline cache file's rules (gpu/pipeline_cache_file.h), without a device: its
// folder, its name, and that only a whole file carrying this device's Vulkan header
// gives data back: any damaged byte, any truncation or another device's data gives none.
#include "gpu/pipeline_cache_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

namespace vkphong::test {
namespace {

namespace fs = std::filesystem;

VkPhysicalDeviceProperties someDevice() {
    VkPhysicalDeviceProperties device{};
    device.vendorID = 0x10005;
    device.deviceID = 0x1234;
    device.driverVersion = 0x00402007;
    for (uint8_t i = 0; i < VK_UUID_SIZE; ++i) device.pipelineCacheUUID[i] = uint8_t(0xa0 + i);
    return device;
}

void putLittleEndian(std::vector<uint8_t>& bytes, std::size_t at, uint32_t value) {
    for (std::size_t i = 0; i < 4; ++i) bytes[at + i] = uint8_t(value >> (8 * i));
}

// VkPipelineCacheHeaderVersionOne for `device`, then `extra` bytes of a driver's own.
std::vector<uint8_t> driverData(const VkPhysicalDeviceProperties& device, std::size_t extra = 5) {
    std::vector<uint8_t> data(32 + extra, 0x5a);
    putLittleEndian(data, 0, 32);
    putLittleEndian(data, 4, VK_PIPELINE_CACHE_HEADER_VERSION_ONE);
    putLittleEndian(data, 8, device.vendorID);
    putLittleEndian(data, 12, device.deviceID);
    std::copy(device.pipelineCacheUUID, device.pipelineCacheUUID + VK_UUID_SIZE, data.begin() + 16);
    return data;
}

bool reads(const std::vector<uint8_t>& file, const std::vector<uint8_t>& data,
           const VkPhysicalDeviceProperties& device = someDevice()) {
    const auto found = gpu::driverDataIn(file, device);
    return found && std::equal(found->begin(), found->end(), data.begin(), data.end());
}

TEST(PipelineCacheFile, givesBackTheDriversDataForTheSameDevice) {
    const std::vector<uint8_t> data = driverData(someDevice());
    EXPECT_TRUE(reads(gpu::pipelineCacheFileBytes(data), data));
    const std::vector<uint8_t> headerOnly = driverData(someDevice(), 0);  // what lavapipe gives
    EXPECT_TRUE(reads(gpu::pipelineCacheFileBytes(headerOnly), headerOnly));
}

TEST(PipelineCacheFile, anyChangedByteIsRefused) {
    const std::vector<uint8_t> file = gpu::pipelineCacheFileBytes(driverData(someDevice()));
    for (std::size_t at = 0; at < file.size(); ++at) {
        std::vector<uint8_t> damaged = file;
        damaged[at] ^= 0x10;
        EXPECT_FALSE(gpu::driverDataIn(damaged, someDevice())) << "byte " << at;
    }
}

TEST(PipelineCacheFile, anyTruncationOrAppendedByteIsRefused) {
    const std::vector<uint8_t> file = gpu::pipelineCacheFileBytes(driverData(someDevice()));
    for (std::size_t size = 0; size < file.size(); ++size)
        EXPECT_FALSE(gpu::driverDataIn(std::span(file).first(size), someDevice())) << size << " bytes";
    std::vector<uint8_t> longer = file;
    longer.push_back(0);
    EXPECT_FALSE(gpu::driverDataIn(longer, someDevice()));
}

TEST(PipelineCacheFile, anotherDevicesOrAMalformedVulkanHeaderIsRefused) {
    const VkPhysicalDeviceProperties device = someDevice();
    const auto refusedWhen = [&](auto change) {
        std::vector<uint8_t> data = driverData(device);
        change(data);
        return !gpu::driverDataIn(gpu::pipelineCacheFileBytes(data), device);
    };
    EXPECT_TRUE(refusedWhen([](auto& d) { putLittleEndian(d, 8, 0x10de); })) << "vendorID";
    EXPECT_TRUE(refusedWhen([](auto& d) { putLittleEndian(d, 12, 0x1235); })) << "deviceID";
    EXPECT_TRUE(refusedWhen([](auto& d) { d[31] ^= 1; })) << "pipelineCacheUUID";
    EXPECT_TRUE(refusedWhen([](auto& d) { putLittleEndian(d, 4, 2); })) << "header version";
    EXPECT_TRUE(refusedWhen([](auto& d) { putLittleEndian(d, 0, 31); })) << "header size under 32";
    EXPECT_TRUE(refusedWhen([](auto& d) { putLittleEndian(d, 0, uint32_t(d.size() + 1)); })) << "header past the end";
    EXPECT_TRUE(refusedWhen([](auto& d) { d.resize(31); })) << "no whole header";
    EXPECT_FALSE(refusedWhen([](auto& d) { putLittleEndian(d, 0, 36); })) << "a longer header is the driver's";
}

TEST(PipelineCacheFile, folderFollowsTheXdgRulesAndCanBeTurnedOff) {
    EXPECT_EQ(gpu::pipelineCacheFolder({nullptr, "/c", "/h"}), fs::path("/c/vkphong"));
    EXPECT_EQ(gpu::pipelineCacheFolder({nullptr, nullptr, "/h"}), fs::path("/h/.cache/vkphong"));
    EXPECT_EQ(gpu::pipelineCacheFolder({nullptr, "", "/h"}), fs::path("/h/.cache/vkphong"));
    EXPECT_EQ(gpu::pipelineCacheFolder({nullptr, "relative", "/h"}), fs::path("/h/.cache/vkphong"))
        << "a relative XDG_CACHE_HOME is ignored";
    EXPECT_EQ(gpu::pipelineCacheFolder({nullptr, nullptr, nullptr}), std::nullopt);
    EXPECT_EQ(gpu::pipelineCacheFolder({nullptr, nullptr, "relative"}), std::nullopt);
    EXPECT_EQ(gpu::pipelineCacheFolder({"0", "/c", "/h"}), std::nullopt) << "VKPHONG_PIPELINE_CACHE=0";
    EXPECT_EQ(gpu::pipelineCacheFolder({"1", "/c", "/h"}), fs::path("/c/vkphong"));
}

TEST(PipelineCacheFile, nameHoldsTheDeviceTheDriverAndTheShaders) {
    const VkPhysicalDeviceProperties device = someDevice();
    const std::string name = gpu::pipelineCacheFileName(device, "0123456789abcdef0123");
    EXPECT_EQ(name, "pipelines-00010005-00001234-00402007-a0a1a2a3a4a5a6a7a8a9aaabacadaeaf-0123456789abcdef.bin");
    VkPhysicalDeviceProperties newerDriver = device;
    newerDriver.driverVersion += 1;
    EXPECT_NE(gpu::pipelineCacheFileName(newerDriver, "0123456789abcdef"), name);
    EXPECT_NE(gpu::pipelineCacheFileName(device, "0123456789abcdee"), name);
}

}  // namespace
}  // namespace vkphong::test
