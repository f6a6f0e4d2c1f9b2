// The viewer's animation clock without a window: playing moves tracked parameters along
// their tracks, a slider's value holds until the time is scrubbed, paused does nothing.
#include "viewer/animation_clock.h"

#include "scenefile/loader.h"

#include <gtest/gtest.h>

namespace vkphong::viewer {
namespace {

// theta follows 0 -> 90 over 2 s (linear), clamped to its max of 60; phi is not tracked.
scene::Scene animatedScene() {
    return scenefile::parseScene(R"({"format": "vkphong-scene/1",
        "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]},
        "parameters": {"theta": {"value": 10, "min": -60, "max": 60}, "phi": {"value": 5}},
        "animation": {"duration": 2, "loop": true, "tracks": {"theta": {"keys": [[0, 0], [2, 90]]}}},
        "root": {}})",
                             "clock.json");
}

TEST(AnimationClock, pausedItChangesNothingAndPlayingFollowsTheTrackClamped) {
    const scene::Scene s = animatedScene();
    viewer::Controls controls(s);
    AnimationClock clock(0.5f);
    clock.advance(1.0f, s, controls);
    EXPECT_FLOAT_EQ(clock.time(), 0.5f);
    EXPECT_FLOAT_EQ(controls.parameterValues()[0], 10.0f);
    clock.togglePlaying();
    clock.advance(0.5f, s, controls);  // t = 1: 45
    EXPECT_FLOAT_EQ(clock.time(), 1.0f);
    EXPECT_FLOAT_EQ(controls.parameterValues()[0], 45.0f);
    clock.advance(0.5f, s, controls);  // t = 1.5: 67.5, clamped to 60
    EXPECT_FLOAT_EQ(controls.parameterValues()[0], 60.0f);
    clock.advance(1.0f, s, controls);  // t = 2.5 wraps to 0.5: 22.5
    EXPECT_FLOAT_EQ(controls.parameterValues()[0], 22.5f);
    EXPECT_FLOAT_EQ(controls.parameterValues()[1], 5.0f);  // untracked
}

TEST(AnimationClock, aSliderHoldsItsParameterWhilePlayingUntilTheTimeIsScrubbed) {
    const scene::Scene s = animatedScene();
    viewer::Controls controls(s);
    AnimationClock clock;
    clock.togglePlaying();
    clock.advance(1.0f, s, controls);
    EXPECT_FLOAT_EQ(controls.parameterValues()[0], 45.0f);
    controls.setParameter(0, -20.0f);  // the user drags theta's slider
    clock.advance(0.2f, s, controls);
    EXPECT_FLOAT_EQ(controls.parameterValues()[0], -20.0f);
    clock.scrub(0.4f, s, controls);  // the time slider: every track again
    EXPECT_FLOAT_EQ(controls.parameterValues()[0], 18.0f);
    clock.advance(0.2f, s, controls);
    EXPECT_FLOAT_EQ(controls.parameterValues()[0], 27.0f);
}

}  // namespace
}  // namespace vkphong::viewer
