// The viewer's light markers against closed forms: a camera at (0, 0, d) looking down
// -z with fovy 90 (f = 1/tan(45) = 1), so a point (x, y, z) lands at
// w/2 (1 + x / (aspect (d - z))), h/2 (1 - y / (d - z)) pixels (Vulkan: y down).
#include "light_markers.h"

#include "scene/matrix_stack.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vkphong::viewer {
namespace {

constexpr float kD = 5.0f, kW = 400.0f, kH = 200.0f, kAspect = kW / kH;

MarkerView camera() {
    MarkerView v;
    v.view = scene::lookAt({0.0f, 0.0f, kD}, {0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f});
    v.projection = scene::perspective(90.0f, kAspect, 0.1f, 100.0f);
    v.extent = {kW, kH};
    v.length = 1.0f;
    return v;
}

glm::vec2 expected(glm::vec3 p) {
    return {kW / 2.0f * (1.0f + p.x / (kAspect * (kD - p.z))), kH / 2.0f * (1.0f - p.y / (kD - p.z))};
}

scene::Light point(glm::vec3 at) {
    scene::Light l;
    l.type = scene::Light::Type::Point;
    l.position = at;
    return l;
}

scene::Light spot(glm::vec3 at, glm::vec3 direction, float cutoff) {
    scene::Light l = point(at);
    l.type = scene::Light::Type::Spot;
    l.direction = direction;
    l.cutoff = cutoff;
    return l;
}

TEST(LightMarkers, aLightOnTheViewAxisLandsAtTheCentre) {
    const scene::Light lights[] = {point({0.0f, 0.0f, 1.0f})};
    const LightMarkers m = lightMarkers(lights, camera());
    ASSERT_EQ(m.dots.size(), 1u);
    EXPECT_NEAR(m.dots[0].at.x, kW / 2.0f, 1e-3f);
    EXPECT_NEAR(m.dots[0].at.y, kH / 2.0f, 1e-3f);
    EXPECT_TRUE(m.lines.empty()) << "a point light is a dot only";
}

TEST(LightMarkers, anOffAxisLightLandsWhereThePerspectiveDivideSays) {
    const glm::vec3 p(1.0f, 1.0f, -3.0f);  // 8 in front of the eye: (1/16, -1/8) in NDC
    const auto at = projectPoint(camera(), p);
    ASSERT_TRUE(at);
    EXPECT_NEAR(at->x, expected(p).x, 1e-3f);
    EXPECT_NEAR(at->y, expected(p).y, 1e-3f);
    EXPECT_LT(at->y, kH / 2.0f) << "up in the world is up on screen (y down)";
}

TEST(LightMarkers, aLightBehindTheEyeHasNoMarker) {
    const scene::Light lights[] = {point({0.0f, 0.0f, 8.0f}), point({0.0f, 0.0f, kD - 0.05f})};  // behind, inside near
    EXPECT_TRUE(lightMarkers(lights, camera()).dots.empty());
}

TEST(LightMarkers, aSpotConesRimIsAtTheCutoffAngleInTheWorld) {
    const scene::Light s = spot({1.0f, 2.0f, 3.0f}, glm::normalize(glm::vec3(1.0f, -2.0f, 0.5f)), 25.0f);
    const std::vector<glm::vec3> rim = coneRim(s, 2.0f);
    ASSERT_EQ(rim.size(), std::size_t(kConeSides));
    for (const glm::vec3& r : rim) {
        EXPECT_NEAR(glm::length(r - s.position), 2.0f, 1e-5f);
        EXPECT_NEAR(glm::degrees(std::acos(glm::dot(glm::normalize(r - s.position), s.direction))), 25.0f, 1e-3f);
    }
}

// A spot at the origin pointing at the eye: its rim is a circle of radius L sin(c) at
// depth d - L cos(c), so every rim point is r = (h/2) L sin(c) / (d - L cos(c)) pixels
// from the centre (x and y alike: f/aspect * w/2 = f * h/2).
TEST(LightMarkers, aSpotFacingTheEyeDrawsItsRimAsACircleOfTheClosedFormRadius) {
    const float cutoff = 30.0f;
    const scene::Light lights[] = {spot({0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, cutoff)};
    const LightMarkers m = lightMarkers(lights, camera());
    ASSERT_EQ(m.lines.size(), std::size_t(2 * kConeSides)) << "a side and a rim edge per side";
    const float c = glm::radians(cutoff);
    const float radius = kH / 2.0f * std::sin(c) / (kD - std::cos(c));
    for (const MarkerLine& line : m.lines) {
        EXPECT_NEAR(glm::length(line.to - glm::vec2(kW, kH) / 2.0f), radius, 1e-2f);
        EXPECT_EQ(line.light, 0u);
    }
}

TEST(LightMarkers, aSpotWithoutAConeDrawsOnlyItsAxis) {
    const scene::Light lights[] = {spot({0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, 180.0f)};
    const LightMarkers m = lightMarkers(lights, camera());
    ASSERT_EQ(m.lines.size(), 1u);
    EXPECT_NEAR(m.lines[0].to.x, expected({0.5f, 0.0f, 0.0f}).x, 1e-3f);
}

TEST(LightMarkers, aSegmentThroughTheNearPlaneIsCutThere) {
    // From the origin to behind the eye along the axis: what is left ends on the axis.
    const auto line = projectSegment(camera(), {0.5f, 0.0f, 0.0f}, {0.5f, 0.0f, 10.0f}, 3);
    ASSERT_TRUE(line);
    EXPECT_NEAR(line->from.x, expected({0.5f, 0.0f, 0.0f}).x, 1e-3f);
    // At the near plane (eye distance 0.1) x = 0.5 is 0.5 / (aspect 0.1) in NDC: far right.
    EXPECT_NEAR(line->to.x, kW / 2.0f * (1.0f + 0.5f / (kAspect * 0.1f)), 0.5f);
    EXPECT_EQ(line->light, 3u);
    EXPECT_FALSE(projectSegment(camera(), {0.0f, 0.0f, 6.0f}, {1.0f, 0.0f, 9.0f}, 0)) << "all behind";
}

TEST(LightMarkers, aDirectionalLightIsAnArrowFromItsSideTowardsTheCentre) {
    scene::Light sun;
    sun.toLight = {1.0f, 0.0f, 0.0f};
    MarkerView v = camera();
    v.sceneCentre = {0.0f, 1.0f, 0.0f};
    const scene::Light lights[] = {sun};
    const LightMarkers m = lightMarkers(lights, v);
    ASSERT_EQ(m.dots.size(), 1u);
    const glm::vec2 tail = expected({1.5f, 1.0f, 0.0f}), tip = expected({0.5f, 1.0f, 0.0f});
    EXPECT_NEAR(m.dots[0].at.x, tail.x, 1e-3f);
    EXPECT_NEAR(m.dots[0].at.y, tail.y, 1e-3f);
    ASSERT_EQ(m.lines.size(), 3u) << "shaft and a two-line head";
    EXPECT_NEAR(m.lines[0].to.x, tip.x, 1e-3f);
    for (std::size_t k = 1; k < 3; ++k) {
        EXPECT_EQ(m.lines[k].from, m.lines[0].to) << "the head is at the tip";
        EXPECT_GT(m.lines[k].to.x, tip.x) << "and points back along the shaft";
    }
}

}  // namespace
}  // namespace vkphong::viewer
