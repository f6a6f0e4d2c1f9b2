// Animation tracks against closed forms: each interpolation, clamping before and after the
// keys, looping, the parameters' min/max, and the loader's checks.
#include "scene/animation.h"
#include "scenefile/loader.h"

#include "scene_json.h"

#include <gtest/gtest.h>

namespace vkphong::scene {
namespace {

Track track(Track::Interpolation interpolation, std::vector<glm::vec2> keys) {
    return Track{0, interpolation, std::move(keys)};
}

TEST(Tracks, stepHoldsEachKeysValueUntilTheNext) {
    const Track t = track(Track::Interpolation::Step, {{0, 10}, {1, 20}, {2, 40}});
    EXPECT_EQ(trackValue(t, 0.0f), 10.0f);
    EXPECT_EQ(trackValue(t, 0.999f), 10.0f);
    EXPECT_EQ(trackValue(t, 1.0f), 20.0f);
    EXPECT_EQ(trackValue(t, 1.5f), 20.0f);
    EXPECT_EQ(trackValue(t, 2.0f), 40.0f);
}

TEST(Tracks, linearIsStraightBetweenKeysAndHoldsTheEndsOutside) {
    const Track t = track(Track::Interpolation::Linear, {{1, -30}, {3, 60}});
    EXPECT_FLOAT_EQ(trackValue(t, 2.0f), 15.0f);
    EXPECT_FLOAT_EQ(trackValue(t, 1.5f), -30.0f + 0.25f * 90.0f);
    EXPECT_EQ(trackValue(t, 0.0f), -30.0f);  // before the first key: the first value
    EXPECT_EQ(trackValue(t, 9.0f), 60.0f);   // after the last: the last
}

TEST(Tracks, cubicCatmullRomReproducesAQuadraticOnItsInnerSegments) {
    // Keys on v = t^2, evenly spaced: the tangents (v[i+1] - v[i-1]) / 2 are the exact
    // derivatives 2t, and a Hermite cubic with exact ends and slopes is exact for t^2.
    const Track t = track(Track::Interpolation::Cubic, {{0, 0}, {1, 1}, {2, 4}, {3, 9}});
    for (const float x : {1.0f, 1.25f, 1.5f, 1.75f, 2.0f}) EXPECT_NEAR(trackValue(t, x), x * x, 1e-5f) << x;
    // The first segment's start tangent is one-sided, (1 - 0) / 1 = 1: at t = 0.5,
    // h00 0 + h10 1 + h01 1 + h11 2 = 0.125 + 0.5 - 0.25 = 0.375.
    EXPECT_NEAR(trackValue(t, 0.5f), 0.375f, 1e-6f);
}

TEST(Tracks, aLoopingAnimationWrapsAtItsDuration) {
    const Animation a{4.0f, true, {}};
    EXPECT_FLOAT_EQ(animationTime(a, 5.0f), 1.0f);
    EXPECT_FLOAT_EQ(animationTime(a, 8.0f), 0.0f);
    EXPECT_FLOAT_EQ(animationTime(a, -1.0f), 3.0f);
    const Animation once{4.0f, false, {}};
    EXPECT_FLOAT_EQ(animationTime(once, 5.0f), 5.0f);
}

Scene animated(const std::string& animation) {
    return scenefile::parseScene(test::withRoot("{}", R"("animation": )" + animation + ","), "x.json");
}

TEST(Tracks, applyingSetsTrackedParametersClampedToTheirRange) {
    // theta has min -90 and max 90 (scene_json.h); h1 is not animated.
    Scene s = animated(R"({"duration": 4, "loop": true, "tracks": {"theta": {"keys": [[0, -30], [2, 150], [4, -30]]}}})");
    applyAnimation(s, 1.0f);
    EXPECT_FLOAT_EQ(s.parameters[1].value, 60.0f);
    applyAnimation(s, 2.0f);
    EXPECT_FLOAT_EQ(s.parameters[1].value, 90.0f);  // 150 clamped to max
    applyAnimation(s, 5.0f);                       // wraps to 1
    EXPECT_FLOAT_EQ(s.parameters[1].value, 60.0f);
    EXPECT_FLOAT_EQ(s.parameters[0].value, 1.0f);
    EXPECT_TRUE(isAnimated(s, 1));
    EXPECT_FALSE(isAnimated(s, 0));
}

std::string errorOf(const std::string& animation) {
    try {
        (void)animated(animation);
    } catch (const import::SceneError& e) {
        return e.what();
    }
    return "(accepted)";
}

TEST(Tracks, theLoaderRefusesBadTracksWithTheirPath) {
    EXPECT_EQ(errorOf(R"({"tracks": {"phi": {"keys": [[0, 1]]}}})"),
              R"(x.json: animation.tracks.phi: unknown parameter "phi" (parameters: h1, theta))");
    EXPECT_EQ(errorOf(R"({"tracks": {"theta": {"keys": [[0, 1], [0, 2]]}}})"),
              "x.json: animation.tracks.theta.keys[1][0]: key times must increase: 0 after 0");
    EXPECT_EQ(errorOf(R"({"tracks": {"theta": {"keys": []}}})"),
              "x.json: animation.tracks.theta.keys: a track needs at least one key [time, value]");
    EXPECT_EQ(errorOf(R"({"tracks": {"theta": {"interpolation": "bezier", "keys": [[0, 1]]}}})"),
              R"(x.json: animation.tracks.theta.interpolation: unknown interpolation "bezier" (supported: step, linear, cubic))");
    EXPECT_EQ(errorOf(R"({"duration": 0, "tracks": {}})"), "x.json: animation.duration: duration must be greater than 0, got 0");
    EXPECT_EQ(errorOf(R"({"loop": true, "tracks": {"theta": {"keys": [[0, 1]]}}})"),
              "x.json: animation: a looping animation needs a duration greater than 0 (or keys after time 0)");
    EXPECT_EQ(errorOf(R"({"tracks": {"theta": {"keys": [[0, 1, 2]]}}})"),
              "x.json: animation.tracks.theta.keys[0]: expected 2 numbers [time, value], got an array of 3");
    EXPECT_EQ(errorOf(R"({"tracks": {"theta": {"keys": [[0, 1]]}}})"), "(accepted)");
}

}  // namespace
}  // namespace vkphong::scene
