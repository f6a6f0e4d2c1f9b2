// The tree panel's text (viewer/tree_text.h): each edge operation with its values
// resolved and its parameters named, the parameters on a node's path, and the draws of
// a node's subtree, on the lecture's robot arm.
#include "viewer/tree_text.h"

#include "scenefile/loader.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace vkphong::viewer {
namespace {

scene::Scene robotArm() { return scenefile::loadScene(std::filesystem::path(VKPHONG_ASSETS_DIR) / "scenes/robot_arm.json"); }

scene::TransformOp op(scene::TransformOp::Kind kind, std::array<scene::Value, 3> vector, scene::Value angle = {}) {
    scene::TransformOp o;
    o.kind = kind;
    o.vector = vector;
    o.angle = angle;
    return o;
}

TEST(TreeText, operationsShowResolvedValuesAndNameTheirParameters) {
    const std::vector<scene::Parameter> params{{"theta", 30.0f}, {"h1", 2.0f}};
    const std::vector<float> values{45.0f, 1.5f};
    using Kind = scene::TransformOp::Kind;
    const scene::Value theta{0.0f, 0u, false}, minusH1{0.0f, 1u, true};
    EXPECT_EQ(opText(op(Kind::Rotate, {{{0}, {1}, {0}}}, theta), params, values), "rotate theta=45 about 0 1 0");
    EXPECT_EQ(opText(op(Kind::Translate, {{{0}, minusH1, {0.25f}}}), params, values), "translate 0 -h1=-1.5 0.25");
    EXPECT_EQ(opText(op(Kind::Scale, {{{2}, {2}, {0.5f}}}), params, values), "scale 2 2 0.5");
}

TEST(TreeText, theLowerArmsPathReadsThetaH1PhiH2AndPsi) {
    const scene::Scene arm = robotArm();
    const std::vector<float> values{10, 20, 30, 1, 2, 1.6f};  // theta phi psi h1 h2 h3
    // world (ground, base / upper_arm / lower_arm), robot_arm.json.
    const std::vector<std::size_t> path{1, 0, 0};
    const scene::Node* node = nodeAt(arm.root, path);
    ASSERT_NE(node, nullptr);
    EXPECT_EQ(node->name, "lower_arm");
    EXPECT_EQ(nodeAt(arm.root, std::vector<std::size_t>{1, 0, 1}), nullptr);
    const std::vector<std::string> used = pathParameters(arm.root, path, arm.parameters, values);
    EXPECT_EQ(used, (std::vector<std::string>{"theta = 10", "h1 = 1", "phi = 20", "h2 = 2", "psi = 30"}));
}

TEST(TreeText, aSubtreesDrawsAreTheRangeOfItsPreorderNodes) {
    scene::DrawList draws(5);
    const std::uint32_t nodes[] = {0, 1, 2, 2, 4};
    for (std::size_t i = 0; i < draws.size(); ++i) draws[i].node = nodes[i];
    EXPECT_EQ(drawRange(draws, 1, 2), (std::pair<std::size_t, std::size_t>{1, 4}));
    EXPECT_EQ(drawRange(draws, 4, 1), (std::pair<std::size_t, std::size_t>{4, 5}));
    EXPECT_EQ(drawRange(draws, 3, 1), (std::pair<std::size_t, std::size_t>{0, 0}));  // node 3 draws nothing
}

TEST(TreeText, childPathOfAPreorderIndexWalksDownToThatNode) {
    const scene::Scene arm = robotArm();  // 0 world, 1 ground, 2 base, 3 upper_arm, 4 lower_arm
    EXPECT_EQ(childPathOf(arm.root, 0), std::vector<std::size_t>{});
    EXPECT_EQ(childPathOf(arm.root, 1), (std::vector<std::size_t>{0}));
    EXPECT_EQ(childPathOf(arm.root, 4), (std::vector<std::size_t>{1, 0, 0}));
    EXPECT_EQ(childPathOf(arm.root, 5), std::nullopt);
}

TEST(TreeText, subtreeSizeCountsTheNodeAndAllBelowIt) {
    scene::Node root;
    root.children.resize(2);
    root.children[0].children.resize(3);
    EXPECT_EQ(subtreeSize(root), 6u);
    EXPECT_EQ(subtreeSize(root.children[0]), 4u);
}

}  // namespace
}  // namespace vkphong::viewer
