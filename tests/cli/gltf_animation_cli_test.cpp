// A glTF model's animation played by the command line: --time moves its nodes, a batch
// of its frames equals single captures at those times, --animation picks another and
// names what there is when it cannot (docs/cli.md, docs/scene_format.md "glTF animation").
#include "batch_fixture.h"

namespace vkphong::test {
namespace {

using GltfAnimationCli = Batch;

const std::string kModel = std::string(VKPHONG_TEST_DATA_DIR) + "/gltf/animated.gltf";

TEST_F(GltfAnimationCli, timeMovesTheAnimatedNodes) {
    ASSERT_EQ(capture(kModel, {"-o", (dir / "t0.png").string()}).status, 0);
    ASSERT_EQ(capture(kModel, {"-o", (dir / "t1.png").string(), "--time", "0.5"}).status, 0);
    EXPECT_NE(readPng((dir / "t0.png").string()).rgba, readPng((dir / "t1.png").string()).rgba)
        << "Spin turns the box by 45 degrees at t = 0.5";
}

// --frames 0:4 --fps 2: times 0, 0.5, 1, 1.5, 2 (the loop's end wraps to 0).
TEST_F(GltfAnimationCli, aBatchOfTheModelsFramesEqualsSingleCapturesAtThoseTimes) {
    const RunResult r = capture(kModel, {"--frames", "0:4", "--fps", "2", "-o", (dir / "f%d.png").string()});
    ASSERT_EQ(r.status, 0) << r.err;
    for (int index = 0; index < 5; ++index)
        expectEqualsSingle(dir / std::string("f").append(std::to_string(index)).append(".png"), kModel, {}, exact(index / 2.0));
    EXPECT_EQ(readPng((dir / "f4.png").string()).rgba, readPng((dir / "f0.png").string()).rgba) << "the loop wraps at 2 s";
}

TEST_F(GltfAnimationCli, animationPicksAnotherAndAnIndexPastTheLastNamesThem) {
    ASSERT_EQ(capture(kModel, {"-o", (dir / "spin.png").string(), "--time", "1"}).status, 0);
    const RunResult bounce = capture(kModel, {"-o", (dir / "bounce.png").string(), "--time", "1", "--animation", "1"});
    ASSERT_EQ(bounce.status, 0) << bounce.err;
    EXPECT_NE(readPng((dir / "spin.png").string()).rgba, readPng((dir / "bounce.png").string()).rgba);
    const RunResult bad = capture(kModel, {"-o", (dir / "x.png").string(), "--animation", "2"});
    EXPECT_EQ(bad.status, 2);
    EXPECT_EQ(bad.err, "vkphong: error: --animation 2: " + kModel + ": the model has 2 animations (0 \"Spin\", 1 \"Bounce\")\n");
    EXPECT_FALSE(fs::exists(dir / "x.png"));
    const RunResult none = capture(kRobot, {"-o", (dir / "y.png").string(), "--animation", "0"});
    EXPECT_EQ(none.status, 2);
    EXPECT_NE(none.err.find("--animation 0: " + kRobot + ": the scene has no glTF animations"), std::string::npos) << none.err;
}

}  // namespace
}  // namespace vkphong::test
