// The panel's light edits (scene/edits.h) keep a light within what the loader accepts:
// each clamp rule against the loader's bounds, refused values that keep the old one,
// and node lights addressed in traversal order so that the frame (worldLights) sees an
// edit at once.
#include "viewer/edits.h"
#include "scenefile/loader.h"
#include "scene/traverse.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace vkphong::viewer {
namespace {

scene::Scene lamps() {
    return scenefile::parseScene(R"({"format": "vkphong-scene/1",
      "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]},
      "materials": {"grey": {"kd": [0.5, 0.5, 0.5]}},
      "lighting": {"lights": [{"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0],
                               "cutoff": 30, "exponent": 4, "attenuation": [1, 0.5, 0]}]},
      "root": {"children": [
        {"name": "a", "lights": [{"type": "point", "position": [1, 0, 0]}]},
        {"name": "b", "transform": [{"translate": [0, 10, 0]}],
         "children": [{"name": "c", "lights": [{"type": "directional", "to_light": [0, 1, 0]},
                                               {"type": "point", "position": [0, 0, 2]}]}]}]}})",
                      "edits_test.json");
}

scene::Light spot() { return lamps().lights[0]; }

// The spot's `field` after an edit that sets it to `value`.
template <typename T>
T after(T scene::Light::*field, T value) {
    scene::Light edited = spot();
    edited.*field = value;
    return checkedLight(spot(), edited).*field;
}

TEST(LightEdits, cutoffAbove90IsTheWidestConeAnd180StaysNoCone) {
    EXPECT_EQ(after(&scene::Light::cutoff, 95.0f), 90.0f);
    EXPECT_EQ(after(&scene::Light::cutoff, -5.0f), 0.0f);
    EXPECT_EQ(after(&scene::Light::cutoff, 180.0f), 180.0f);
    EXPECT_EQ(after(&scene::Light::cutoff, 45.5f), 45.5f);
    EXPECT_EQ(after(&scene::Light::cutoff, std::numeric_limits<float>::quiet_NaN()), 30.0f) << "NaN keeps the old cutoff";
}

TEST(LightEdits, exponentIsClampedTo0To128) {
    EXPECT_EQ(after(&scene::Light::exponent, 200.0f), 128.0f);
    EXPECT_EQ(after(&scene::Light::exponent, -1.0f), 0.0f);
    EXPECT_EQ(after(&scene::Light::exponent, 17.5f), 17.5f);
}

TEST(LightEdits, negativeAttenuationIsZeroAndAllZeroIsNotTaken) {
    scene::Light l = spot();
    l.attenuation = {-1.0f, 2.0f, -0.5f};
    EXPECT_EQ(checkedLight(spot(), l).attenuation, glm::vec3(0.0f, 2.0f, 0.0f));
    l.attenuation = {0.0f, 0.0f, 0.0f};
    EXPECT_EQ(checkedLight(spot(), l).attenuation, glm::vec3(1.0f, 0.5f, 0.0f)) << "all zero keeps the old one";
    l.attenuation = {-3.0f, -1.0f, 0.0f};  // all clamp to zero: refused as well
    EXPECT_EQ(checkedLight(spot(), l).attenuation, glm::vec3(1.0f, 0.5f, 0.0f));
}

TEST(LightEdits, aZeroDirectionIsNotTakenAndOthersAreNormalised) {
    scene::Light l = spot();
    l.direction = glm::vec3(0.0f);
    EXPECT_EQ(checkedLight(spot(), l).direction, glm::vec3(0.0f, -1.0f, 0.0f));
    l.direction = {3.0f, 0.0f, 4.0f};
    const glm::vec3 d = checkedLight(spot(), l).direction;
    EXPECT_FLOAT_EQ(d.x, 0.6f);
    EXPECT_FLOAT_EQ(d.z, 0.8f);
    l.toLight = glm::vec3(0.0f);
    EXPECT_EQ(checkedLight(spot(), l).toLight, spot().toLight);
}

TEST(LightEdits, intensityAbove1IsKeptNegativeIsZeroAndTheTypeNeverChanges) {
    scene::Light l = spot();
    l.intensity = {3.0f, -1.0f, 0.5f};
    l.type = scene::Light::Type::Point;
    l.position = {1.0f, std::numeric_limits<float>::infinity(), 2.0f};
    const scene::Light checked = checkedLight(spot(), l);
    EXPECT_EQ(checked.intensity, glm::vec3(3.0f, 0.0f, 0.5f));
    EXPECT_EQ(checked.type, scene::Light::Type::Spot);
    EXPECT_EQ(checked.position, glm::vec3(0.0f, 4.0f, 0.0f)) << "a position that is not finite is not taken";
}

TEST(LightEdits, setLightReportsAChangeOnlyWhenOneWasMade) {
    scene::Scene s = lamps();
    scene::Light l = s.lights[0];
    EXPECT_FALSE(setLight(s, 0, l));
    l.attenuation = glm::vec3(0.0f);
    EXPECT_FALSE(setLight(s, 0, l)) << "a refused edit changes nothing";
    l.exponent = 9.0f;
    EXPECT_TRUE(setLight(s, 0, l));
    EXPECT_EQ(s.lights[0].exponent, 9.0f);
    EXPECT_FALSE(setLight(s, 1, l)) << "no light 1";
}

TEST(NodeLightEdits, refsFollowTraversalOrderAndTheFrameSeesTheEdit) {
    scene::Scene s = lamps();
    const std::vector<NodeLightRef> refs = nodeLights(s);
    ASSERT_EQ(refs.size(), 3u);
    EXPECT_EQ(refs[0].nodeName, "a");
    EXPECT_EQ(refs[2].childPath, (std::vector<std::size_t>{1, 0}));
    EXPECT_EQ(refs[2].index, 1u);
    scene::Light moved = *findNodeLight(s, refs[2]);
    moved.position = {0.0f, 0.0f, 5.0f};
    EXPECT_TRUE(setNodeLight(s, refs[2], moved));
    // Placed by node b's translate (0, 10, 0): the k-th ref is world light 1 + k.
    const std::vector<scene::Light> world = scene::worldLights(s, s.parameterValues());
    ASSERT_EQ(world.size(), 4u);
    EXPECT_EQ(world[3].position, glm::vec3(0.0f, 10.0f, 5.0f));
    EXPECT_EQ(world[1].position, glm::vec3(1.0f, 0.0f, 0.0f));
}

TEST(NodeLightEdits, aRefTheTreeNoLongerHasFindsNothingAndEditsNothing) {
    scene::Scene s = lamps();
    const NodeLightRef gone{{1, 3}, 0, "c"};
    EXPECT_EQ(findNodeLight(s, gone), nullptr);
    EXPECT_FALSE(setNodeLight(s, gone, scene::Light{}));
    const NodeLightRef past{{0}, 1, "a"};
    EXPECT_EQ(findNodeLight(s, past), nullptr);
}

}  // namespace
}  // namespace vkphong::viewer
