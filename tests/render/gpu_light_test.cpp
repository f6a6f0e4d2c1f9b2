// toGpu: the GpuLight encoding shared.h documents and lighting.glsl's lightAt reads.
//     toLight     xyz: to_light (w = 0, directional) or the position (w = 1)
//     intensity   rgb: Ld, a: the spot exponent
//     spot        xyz: D, w: cos(cutoff), or -2 for no cone (cutoff 180, point, directional)
//     attenuation xyz: k0, k1, k2; (1, 0, 0) for a directional light
#include "render/frame.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vkphong::render {
namespace {

using scene::Light;

TEST(ToGpu, aDirectionalLightHasWZeroAndNoFalloffOrCone) {
    Light l;
    l.toLight = {0.6f, 0.8f, 0.0f};
    l.intensity = {2.0f, 0.5f, 0.25f};
    l.attenuation = {0.0f, 0.0f, 3.0f};  // ignored: a directional light does not fall off
    const shader::GpuLight g = toGpu(l);
    EXPECT_EQ(g.toLight, glm::vec4(0.6f, 0.8f, 0.0f, 0.0f));
    EXPECT_EQ(glm::vec3(g.intensity), glm::vec3(2.0f, 0.5f, 0.25f));
    EXPECT_EQ(g.spot.w, -2.0f);
    EXPECT_EQ(glm::vec3(g.attenuation), glm::vec3(1.0f, 0.0f, 0.0f));
}

TEST(ToGpu, aPointLightHasItsPositionWithWOneAndItsAttenuation) {
    Light l;
    l.type = Light::Type::Point;
    l.position = {1.0f, -2.0f, 3.0f};
    l.intensity = {3.0f, 3.0f, 3.0f};  // above 1 is carried as is
    l.attenuation = {0.5f, 0.25f, 0.125f};
    const shader::GpuLight g = toGpu(l);
    EXPECT_EQ(g.toLight, glm::vec4(1.0f, -2.0f, 3.0f, 1.0f));
    EXPECT_EQ(glm::vec3(g.intensity), glm::vec3(3.0f));
    EXPECT_EQ(g.spot.w, -2.0f);  // no cone
    EXPECT_EQ(glm::vec3(g.attenuation), glm::vec3(0.5f, 0.25f, 0.125f));
}

TEST(ToGpu, aSpotCarriesDTheCosineOfItsCutoffAndItsExponent) {
    Light l;
    l.type = Light::Type::Spot;
    l.position = {0.0f, 4.0f, 0.0f};
    l.direction = {0.0f, -1.0f, 0.0f};
    l.cutoff = 60.0f;
    l.exponent = 8.0f;
    const shader::GpuLight g = toGpu(l);
    EXPECT_EQ(g.toLight, glm::vec4(0.0f, 4.0f, 0.0f, 1.0f));
    EXPECT_EQ(glm::vec3(g.spot), glm::vec3(0.0f, -1.0f, 0.0f));
    EXPECT_NEAR(g.spot.w, 0.5f, 1e-6f);  // cos 60
    EXPECT_EQ(g.intensity.a, 8.0f);
    EXPECT_EQ(glm::vec3(g.attenuation), glm::vec3(1.0f, 0.0f, 0.0f));  // the default
    l.cutoff = 90.0f;
    EXPECT_NEAR(toGpu(l).spot.w, 0.0f, 1e-6f);
    l.cutoff = 180.0f;  // no cone, as in GL; -2 is below any cosine
    EXPECT_EQ(toGpu(l).spot.w, -2.0f);
}

}  // namespace
}  // namespace vkphong::render
