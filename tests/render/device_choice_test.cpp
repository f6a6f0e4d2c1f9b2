// gpu::chooseDevice on made-up device lists: --device as an index or as whole words.
#include "gpu/device.h"

#include <gtest/gtest.h>

namespace vkphong::gpu {
namespace {

const std::vector<DeviceCandidate> kDevices{
    {VK_NULL_HANDLE, "llvmpipe (LLVM 15.0.6, 256 bits)", VK_PHYSICAL_DEVICE_TYPE_CPU, VK_API_VERSION_1_3, true},
    {VK_NULL_HANDLE, "AMD Radeon RX 6600 (RADV NAVI23)", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, VK_API_VERSION_1_3, true},
    {VK_NULL_HANDLE, "Old GPU 1.0", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU, VK_API_VERSION_1_0, false},
};

std::string errorOf(std::string_view filter) {
    try {
        chooseDevice(kDevices, filter);
    } catch (const DeviceNotFoundError& e) {
        return e.what();
    }
    return "";
}

TEST(DeviceChoice, withoutAFilterAGpuIsPreferredOverLavapipe) { EXPECT_EQ(chooseDevice(kDevices, ""), 1u); }

TEST(DeviceChoice, digitsAreAnIndexAsInfoListsThem) {
    // "0" is also a word of "15.0.6" (device 0), so "1" is the telling case: as a name
    // it would match nothing usable, as an index it is the GPU.
    EXPECT_EQ(chooseDevice(kDevices, "0"), 0u);
    EXPECT_EQ(chooseDevice(kDevices, "1"), 1u);
}

TEST(DeviceChoice, anIndexOutOfRangeOrUnusableIsRefused) {
    EXPECT_EQ(errorOf("7"), "device \"7\": no device [7] (devices: \"llvmpipe (LLVM 15.0.6, 256 bits)\", "
                            "\"AMD Radeon RX 6600 (RADV NAVI23)\", \"Old GPU 1.0\")");
    EXPECT_EQ(errorOf("2"), "device \"2\": device [2] Old GPU 1.0 is not usable: it needs Vulkan 1.3 and a "
                            "graphics queue");
}

TEST(DeviceChoice, namesMatchAsWholeWordsIgnoringCase) {
    EXPECT_EQ(chooseDevice(kDevices, "llvmpipe"), 0u);
    EXPECT_EQ(chooseDevice(kDevices, "LLVM"), 0u);
    EXPECT_EQ(chooseDevice(kDevices, "radv"), 1u);
    EXPECT_EQ(chooseDevice(kDevices, "rx 6600"), 1u);
    EXPECT_EQ(chooseDevice(kDevices, "15.0.6"), 0u);
}

TEST(DeviceChoice, partsOfWordsDoNotMatch) {
    EXPECT_NE(errorOf("pipe"), "");
    EXPECT_NE(errorOf("adeon"), "");
    EXPECT_NE(errorOf("5.0"), "");  // inside "15.0.6"
}

TEST(DeviceChoice, anUnusableDeviceIsNotChosenByName) {
    EXPECT_EQ(errorOf("old gpu"), "device \"old gpu\": no usable Vulkan device matches (devices: "
                                  "\"llvmpipe (LLVM 15.0.6, 256 bits)\", \"AMD Radeon RX 6600 (RADV NAVI23)\", "
                                  "\"Old GPU 1.0\")");
}

}  // namespace
}  // namespace vkphong::gpu
