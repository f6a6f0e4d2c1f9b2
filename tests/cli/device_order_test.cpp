// The instance and device are made while the scene loads (src/capture/capture_gpu.h), yet
// what the user sees of a broken input stays as when nothing of Vulkan existed before the
// checks: the input's own message and exit status, with a Vulkan driver or none, and with a
// --device that matches nothing.
#include "cli_fixture.h"

namespace vkphong::test {
namespace {

class DeviceOrder : public Cli {
protected:
    // `capture SCENE -o DIR/x.png EXTRA...` with `env`.
    RunResult capture(const fs::path& scene, std::vector<std::string> extra, const std::vector<std::string>& env = {}) {
        std::vector<std::string> args{"capture", scene.string(), "-o", (dir / "x.png").string(), "--width", "32",
                                      "--height", "32"};
        args.insert(args.end(), extra.begin(), extra.end());
        return vkphong(args, env);
    }
    std::vector<std::string> noDriver() const {
        return {"VK_ICD_FILENAMES=" + (dir / "no-driver.json").string(), "VKPHONG_VALIDATION=0"};
    }
};

TEST_F(DeviceOrder, aBrokenSceneGivesItsOwnMessageWithNoDriverOrNoMatchingDevice) {
    const fs::path scene = write("broken.json", "{\"root\": {\"children\": [ }");
    const RunResult withDevice = capture(scene, {});
    ASSERT_EQ(withDevice.status, 2) << withDevice.err;
    ASSERT_NE(withDevice.err.find("broken.json"), std::string::npos) << withDevice.err;
    for (const RunResult& r : {capture(scene, {}, noDriver()), capture(scene, {"--device", "voodoo"}),
                               capture(scene, {"--timings"}, noDriver())}) {
        EXPECT_EQ(r.status, withDevice.status) << r.err;
        EXPECT_EQ(r.err, withDevice.err);
    }
    EXPECT_EQ(filesInDir(), 1u);  // only broken.json
}

TEST_F(DeviceOrder, aBatchOfAnUnknownParameterGivesItsOwnMessageWithNoDriver) {
    const std::vector<std::string> args{"capture", kRobot, "--sweep", "nope=0:1:2", "-o", (dir / "%d.png").string()};
    const RunResult withDevice = vkphong(args);
    ASSERT_EQ(withDevice.status, 2) << withDevice.err;
    ASSERT_NE(withDevice.err.find("nope"), std::string::npos) << withDevice.err;
    const RunResult r = vkphong(args, noDriver());
    EXPECT_EQ(r.status, withDevice.status) << r.err;
    EXPECT_EQ(r.err, withDevice.err);
    EXPECT_EQ(filesInDir(), 0u);
}

TEST_F(DeviceOrder, anUnwritableOutputIsReportedBeforeAMissingDriver) {
    const std::string out = (dir / "missing" / "x.png").string();
    const RunResult r = vkphong({"capture", kRobot, "-o", out}, noDriver());
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("Vulkan"), std::string::npos) << r.err;
}

TEST_F(DeviceOrder, noDriverIsStillReportedOnceTheInputsAreGood) {
    const RunResult r = capture(kRobot, {"--timings"}, noDriver());
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find("no Vulkan device"), std::string::npos) << r.err;
    // The scene's phases were timed first: its checks passed before the error was given.
    EXPECT_NE(r.err.find("vkphong-timing setup"), std::string::npos) << r.err;
    EXPECT_EQ(filesInDir(), 0u);
}

}  // namespace
}  // namespace vkphong::test
