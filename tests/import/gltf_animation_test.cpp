// glTF node animation against closed forms: slerp between rotation keys, STEP, the
// CUBICSPLINE formula of the glTF specification (Appendix C), and animated.gltf
// (make_animated.py) played through the Pose as a model file and as a scene's import.
#include "scene/animation.h"
#include "scene/model_animation.h"
#include "scene/pose.h"
#include "scene/traverse.h"
#include "scenefile/loader.h"
#include "scenefile/model_scene.h"

#include "gltf_data.h"
#include "test_util.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace vkphong::import {
namespace {

using scene::Channel;
using test::gltfData;
using test::Ry;
using test::S;
using test::T;

std::vector<float> yTurn(double degrees) {
    const double h = degrees * std::numbers::pi / 360.0;
    return {0.0f, float(std::sin(h)), 0.0f, float(std::cos(h))};
}

Channel rotation(std::vector<float> times, std::vector<std::vector<float>> keys) {
    Channel c;
    c.width = 4;
    c.rotation = true;
    c.times = std::move(times);
    for (const auto& k : keys) c.values.insert(c.values.end(), k.begin(), k.end());
    return c;
}

void expectQuaternion(const std::vector<float>& got, const std::vector<float>& want) {
    ASSERT_EQ(got.size(), 4u);
    for (std::size_t j = 0; j < 4; ++j) EXPECT_NEAR(got[j], want[j], 1e-6) << j;
}

TEST(GltfChannels, linearRotationIsTheSlerpOfItsKeys) {
    const Channel c = rotation({0, 2}, {yTurn(0), yTurn(120)});
    // slerp(q0, q1, s) turns by s times the angle between them: 0.25 * 120 = 30 degrees.
    expectQuaternion(scene::channelValue(c, 0.5f), yTurn(30));
    expectQuaternion(scene::channelValue(c, 1.0f), yTurn(60));
    expectQuaternion(scene::channelValue(c, -1.0f), yTurn(0));  // before the keys: the first
    expectQuaternion(scene::channelValue(c, 5.0f), yTurn(120));  // after: the last
}

TEST(GltfChannels, slerpTakesTheShorterArcWhenTheKeysAreOnOppositeHemispheres) {
    std::vector<float> far = yTurn(90);
    for (float& x : far) x = -x;  // the same rotation as yTurn(90), dot with yTurn(0) < 0
    const Channel c = rotation({0, 1}, {yTurn(0), far});
    std::vector<float> got = scene::channelValue(c, 0.5f);
    // 45 degrees, not the long way round (which would pass through 180): q or -q.
    if (got[3] < 0) for (float& x : got) x = -x;
    expectQuaternion(got, yTurn(45));
}

TEST(GltfChannels, stepHoldsTheKeyAtOrBeforeT) {
    Channel c;
    c.interpolation = Channel::Interpolation::Step;
    c.times = {0, 1};
    c.values = {0, 0, 0, 1, 2, 3};
    EXPECT_EQ(scene::channelValue(c, 0.99f), (std::vector<float>{0, 0, 0}));
    EXPECT_EQ(scene::channelValue(c, 1.0f), (std::vector<float>{1, 2, 3}));
}

// p(s) = (2s^3 - 3s^2 + 1) v0 + (s^3 - 2s^2 + s) h b0 + (-2s^3 + 3s^2) v1 + (s^3 - s^2) h a1
TEST(GltfChannels, cubicSplineIsTheSpecificationsHermiteFormula) {
    Channel c;
    c.width = 3;
    c.interpolation = Channel::Interpolation::CubicSpline;
    c.times = {1, 3};  // h = 2
    // key 0: in (9, 9, 9) unused, value (0, 1, 2), out b0 (1, 0, -1);
    // key 1: in a1 (2, 2, 2), value (4, 5, 6), out (9, 9, 9) unused.
    c.values = {9, 9, 9, 0, 1, 2, 1, 0, -1, 2, 2, 2, 4, 5, 6, 9, 9, 9};
    const double s = 0.25, h = 2.0;
    const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s, h01 = -2 * s * s * s + 3 * s * s,
                 h11 = s * s * s - s * s;
    const std::vector<float> got = scene::channelValue(c, 1.5f);
    const double v0[] = {0, 1, 2}, b0[] = {1, 0, -1}, v1[] = {4, 5, 6}, a1[] = {2, 2, 2};
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(got[j], h00 * v0[j] + h10 * h * b0[j] + h01 * v1[j] + h11 * h * a1[j], 1e-5) << j;
    EXPECT_EQ(scene::channelValue(c, 3.0f), (std::vector<float>{4, 5, 6}));
}

glm::dmat4 modelOf(const scene::Scene& s, float t, std::size_t draw) {
    scene::Pose pose = scene::filePose(s);
    scene::applyAnimation(s, t, pose);
    scene::MatrixStack stack;
    return glm::dmat4(scene::traverse(s, pose.parameters, stack).at(draw).model);
}

void expectNearMatrix(const glm::dmat4& got, const glm::dmat4& want) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(got[c][r], want[c][r], 1e-5) << c << "," << r;
}

TEST(GltfAnimation, aModelFilePlaysItsFirstAnimationOnItsNodes) {
    const scene::Scene s = scenefile::sceneForModel(gltfData("animated.gltf"), {});
    ASSERT_EQ(s.modelAnimations.size(), 2u);
    EXPECT_EQ(s.modelAnimations[0].name, "Spin");
    ASSERT_TRUE(s.animation);
    EXPECT_EQ(s.animation->name, "Spin");
    EXPECT_FLOAT_EQ(s.animation->duration, 2.0f);
    EXPECT_TRUE(s.animation->loop);
    // Spinner: STEP translation (0 until t = 1, then x = 1), slerp 0 -> 90 -> 180 degrees.
    expectNearMatrix(modelOf(s, 0.5f, 0), Ry(45));
    expectNearMatrix(modelOf(s, 1.5f, 0), T(1, 0, 0) * Ry(135));
    // Bouncer: not animated by Spin: its own T * S.
    expectNearMatrix(modelOf(s, 1.5f, 1), T(2, 0, 0) * S(0.5, 0.5, 0.5));
    // The loop wraps at 2 s: t = 2.5 is t = 0.5.
    expectNearMatrix(modelOf(s, 2.5f, 0), Ry(45));
}

TEST(GltfAnimation, selectingTheSecondAnimationReplacesTheFirstsChannels) {
    scene::Scene s = scenefile::sceneForModel(gltfData("animated.gltf"), {});
    scene::selectModelAnimation(s, 1);
    EXPECT_EQ(s.animation->name, "Bounce");
    ASSERT_EQ(s.animation->channels.size(), 1u);
    expectNearMatrix(modelOf(s, 0.5f, 0), glm::dmat4(1.0));  // Spin no longer plays
    // The Hermite curve from (2, 0, 0) to (2, 1, 0), h = 2, b0 = (0, 2, 0), a1 = (0, -1, 0).
    const double sv = 0.5, h = 2.0;
    const double y = (-2 * sv * sv * sv + 3 * sv * sv) * 1 + (sv * sv * sv - 2 * sv * sv + sv) * h * 2 +
                     (sv * sv * sv - sv * sv) * h * -1;
    expectNearMatrix(modelOf(s, 1.0f, 1), T(2, y, 0) * S(0.5, 0.5, 0.5));
    EXPECT_THROW(scene::selectModelAnimation(s, 2), std::out_of_range);
}

TEST(GltfAnimation, theAnimatedPropertiesBecomeParametersNamedByNodeAndPath) {
    const scene::Scene s = scenefile::sceneForModel(gltfData("animated.gltf"), {});
    std::vector<std::string> names;
    for (const scene::Parameter& p : s.parameters) names.push_back(p.name);
    EXPECT_EQ(names, (std::vector<std::string>{"nodes[0].translation.x", "nodes[0].translation.y", "nodes[0].translation.z",
                                               "nodes[0].rotation.x", "nodes[0].rotation.y", "nodes[0].rotation.z",
                                               "nodes[0].rotation.w", "nodes[1].translation.x", "nodes[1].translation.y",
                                               "nodes[1].translation.z"}));
    EXPECT_FLOAT_EQ(s.parameters[7].value, 2.0f);  // the node's own translation: the rest pose
    EXPECT_FLOAT_EQ(s.parameters[6].value, 1.0f);  // no rotation: the identity quaternion
}

std::string importScene(const std::string& extra) {
    return R"({"format": "vkphong-scene/1", "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]},
      "root": {"children": [{"name": "a", "import": ")" + gltfData("animated.gltf").string() + "\"" + extra + R"(},
                            {"name": "b", "transform": [{"translate": [0, 5, 0]}], "import": ")" +
           gltfData("animated.gltf").string() + R"("}]}})";
}

TEST(GltfAnimation, aSceneImportPlaysTheAnimationItNamesAndOnlyThatImportMoves) {
    const scene::Scene s = scenefile::parseScene(importScene(R"(, "animation": "Spin")"), "x.json", {});
    ASSERT_TRUE(s.animation);
    EXPECT_EQ(s.modelAnimation, std::optional<std::size_t>(0));
    expectNearMatrix(modelOf(s, 0.5f, 0), Ry(45));
    expectNearMatrix(modelOf(s, 0.5f, 2), T(0, 5, 0));  // the second import's Spinner stands still
    // Each import's parameters are its own.
    EXPECT_EQ(s.parameters.at(0).name, gltfData("animated.gltf").string() + ":nodes[0].translation.x");
    EXPECT_EQ(s.parameters.at(10).name, gltfData("animated.gltf").string() + "#2:nodes[0].translation.x");
}

TEST(GltfAnimation, aSceneWithoutAnAnimationKeyPlaysNothingAndAnUnknownNameIsRefused) {
    const scene::Scene s = scenefile::parseScene(importScene(""), "x.json", {});
    EXPECT_FALSE(s.animation);
    EXPECT_EQ(s.modelAnimations.size(), 2u);
    try {
        (void)scenefile::parseScene(importScene(R"(, "animation": "Walk")"), "x.json", {});
        FAIL() << "no error";
    } catch (const std::exception& e) {
        EXPECT_STREQ(e.what(), "x.json: root.children[0].animation: no animation named \"Walk\" (the model has 2: 0 \"Spin\", 1 \"Bounce\")");
    }
}

}  // namespace
}  // namespace vkphong::import
