// The traversal trace inspect prints: the same draws as traverse(), bit for bit, pushes
// and pops that balance, the depths a GL program's glPushMatrix calls would give, and
// each operation's arguments with the parameters they read.
#include "scenefile/loader.h"
#include "scene/traversal_trace.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

namespace vkphong::scene {
namespace {

using Kind = TraceEvent::Kind;

Scene lectureScene(const std::string& name) {
    return scenefile::loadScene(std::string(VKPHONG_ASSETS_DIR "/scenes/") + name + ".json");
}

bool sameBits(const auto& a, const auto& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expectTraverseDraws(const Scene& scene, const std::vector<float>& parameters) {
    MatrixStack stack;
    const DrawList expected = traverse(scene, parameters, stack);
    const DrawList traced = traceTraversal(scene, parameters).draws();
    ASSERT_EQ(traced.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        SCOPED_TRACE("draw " + std::to_string(i));
        EXPECT_EQ(traced[i].node, expected[i].node);
        EXPECT_EQ(traced[i].geometry, expected[i].geometry);
        EXPECT_EQ(traced[i].mesh, expected[i].mesh);
        EXPECT_EQ(traced[i].material, expected[i].material);
        EXPECT_TRUE(sameBits(traced[i].model, expected[i].model));
        EXPECT_TRUE(sameBits(traced[i].normal, expected[i].normal));
        EXPECT_EQ(traced[i].mirrored, expected[i].mirrored);
    }
}

TEST(TraversalTrace, robotArmDrawsAreTraversesExactly) {
    const Scene scene = lectureScene("robot_arm");
    expectTraverseDraws(scene, scene.parameterValues());
    expectTraverseDraws(scene, {-120, 90, 45, 2.5, 0.7, 3});
}

TEST(TraversalTrace, humanFigureDrawsAreTraversesExactly) {
    const Scene scene = lectureScene("human_figure");
    expectTraverseDraws(scene, scene.parameterValues());
}

TEST(TraversalTrace, pushesAndPopsBalanceAndDepthCountsTheOpenPushes) {
    for (const char* name : {"robot_arm", "human_figure", "connecting_primitives"}) {
        SCOPED_TRACE(name);
        const Scene scene = lectureScene(name);
        const Trace trace = traceTraversal(scene, scene.parameterValues());
        std::size_t open = 0, deepest = 0;
        for (const TraceEvent& e : trace.events) {
            if (e.kind == Kind::Push) deepest = std::max(deepest, ++open);
            if (e.kind == Kind::Pop) {
                ASSERT_GT(open, 0u) << "a pop with no push open";
                --open;
            }
            EXPECT_EQ(e.depth, open);
        }
        EXPECT_EQ(open, 0u);
        EXPECT_EQ(trace.maxDepth, deepest);
    }
}

// world, base, upper_arm, lower_arm: four nodes' pushes, and the lower arm's box its own.
TEST(TraversalTrace, robotArmIsFivePushesDeepAtTheLowerArmsBox) {
    const Scene scene = lectureScene("robot_arm");
    const Trace trace = traceTraversal(scene, scene.parameterValues());
    EXPECT_EQ(trace.maxDepth, 5u);
    const TraceEvent& last = *std::find_if(trace.events.rbegin(), trace.events.rend(),
                                           [](const TraceEvent& e) { return e.kind == Kind::Draw; });
    EXPECT_EQ(last.depth, 5u);
    // theta, h1, phi, h2, psi on the path and h3 in the box's own scale (file order: theta 0,
    // phi 1, psi 2, h1 3, h2 4, h3 5).
    EXPECT_EQ(last.parameters, (std::vector<std::uint32_t>{0, 3, 1, 4, 2, 5}));
}

TEST(TraversalTrace, aGeometryWithoutItsOwnTransformIsDrawnWithoutAPush) {
    const Scene scene = scenefile::parseScene(R"({"format": "vkphong-scene/1",
        "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]},
        "parameters": {"a": {"value": 30}},
        "materials": {"m": {}}, "root": {"name": "r", "children": [{"name": "c",
          "transform": [{"rotate": {"angle": "-a", "axis": [0, 0, 1]}}],
          "geometry": [{"mesh": "box", "material": "m"}]}]}})",
                                               "t.json");
    const Trace trace = traceTraversal(scene, scene.parameterValues());
    std::vector<Kind> kinds;
    for (const TraceEvent& e : trace.events) kinds.push_back(e.kind);
    EXPECT_EQ(kinds, (std::vector<Kind>{Kind::EnterNode, Kind::Push, Kind::EnterNode, Kind::Push, Kind::Op,
                                        Kind::Draw, Kind::Pop, Kind::LeaveNode, Kind::Pop, Kind::LeaveNode}));
    const TraceEvent& rotate = trace.events[4];
    ASSERT_EQ(rotate.op.arguments.size(), 4u);
    EXPECT_EQ(rotate.op.arguments[0].value, -30.0f);
    EXPECT_EQ(rotate.op.arguments[0].parameter, 0u);
    EXPECT_TRUE(rotate.op.arguments[0].negate);
    EXPECT_FALSE(rotate.op.arguments[3].parameter.has_value());
    EXPECT_EQ(rotate.op.arguments[3].value, 1.0f);
    EXPECT_EQ(trace.events[5].depth, 2u);
    EXPECT_EQ(trace.events[5].node, 1u);
    EXPECT_TRUE(sameBits(trace.events[5].local, rotation(-30.0f, {0, 0, 1})));
}

}  // namespace
}  // namespace vkphong::scene
