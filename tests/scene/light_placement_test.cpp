// Lights in nodes (docs/scene_format.md, "Point and spot lights"): placed() and
// worldLights() against matrices written out by hand. A position goes through the full
// matrix, a direction (a spot's D, a directional light's to_light) through the upper
// 3x3 and is normalised; a non-uniform scale tilts a direction the way it tilts a line.
#include "scenefile/loader.h"
#include "scene/traverse.h"

#include "test_util.h"

#include <string>

namespace vkphong::scene {
namespace {

using test::expectNear;
using test::Rx;
using test::Ry;
using test::Rz;
using test::S;
using test::T;

Scene parse(const std::string& lighting, const std::string& root, const std::string& parameters = "{}") {
    return scenefile::parseScene(R"({"format": "vkphong-scene/1",
        "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]},
        "lighting": )" + lighting + R"(, "parameters": )" + parameters + R"(, "root": )" + root + "}",
                      "t.json");
}

Light spot(glm::vec3 position, glm::vec3 direction) {
    Light l;
    l.type = Light::Type::Spot;
    l.position = position;
    l.direction = direction;
    l.cutoff = 30.0f;
    l.exponent = 4.0f;
    l.attenuation = {1.0f, 0.5f, 0.25f};
    return l;
}

TEST(Placed, positionByTheFullMatrixDirectionByTheUpper3x3) {
    const glm::dmat4 m = T(1, 2, 3) * Rz(90);  // turns +x into +y, then moves by (1, 2, 3)
    const Light out = placed(spot({2, 0, 0}, {1, 0, 0}), glm::mat4(m));
    expectNear(out.position, glm::dvec3(1, 4, 3), 1e-6);    // Rz(90) (2, 0, 0) = (0, 2, 0), + t
    expectNear(out.direction, glm::dvec3(0, 1, 0), 1e-6);   // the translation does not move D
    EXPECT_EQ(out.type, Light::Type::Spot);                  // the rest is copied
    EXPECT_EQ(out.cutoff, 30.0f);
    EXPECT_EQ(out.exponent, 4.0f);
    EXPECT_EQ(out.attenuation, glm::vec3(1.0f, 0.5f, 0.25f));
}

TEST(Placed, aNonUniformScaleTiltsTheDirectionAndItIsNormalised) {
    // S(2, 1, 1) maps (1, 1, 0) to (2, 1, 0): D is that, normalised to (2, 1, 0) / sqrt 5.
    const Light out = placed(spot({1, 1, 1}, glm::normalize(glm::vec3(1, 1, 0))), glm::mat4(S(2, 1, 1)));
    expectNear(out.direction, glm::dvec3(2, 1, 0) / std::sqrt(5.0), 1e-6);
    expectNear(out.position, glm::dvec3(2, 1, 1), 1e-6);
    EXPECT_NEAR(glm::length(out.direction), 1.0, 1e-6);
}

TEST(Placed, aDirectionalLightsToLightTurnsWithTheNode) {
    Light l;
    l.toLight = {0, 0, 1};
    const Light out = placed(l, glm::mat4(T(5, 5, 5) * Rx(-90) * S(3, 3, 3)));  // Rx(-90): +z to +y
    expectNear(out.toLight, glm::dvec3(0, 1, 0), 1e-6);
    EXPECT_EQ(out.type, Light::Type::Directional);
}

TEST(WorldLights, sceneLightsFirstThenNodeLightsPlacedByTheNodesMatrixAtTheseParameters) {
    const Scene s = parse(
        R"({"lights": [{"type": "directional", "to_light": [0, 0, 1]}]})",
        R"({"transform": [{"translate": [0, 1, 0]}],
            "children": [{"transform": [{"rotate": {"angle": "a", "axis": [0, 1, 0]}}, {"scale": [1, 2, 1]}],
              "lights": [{"type": "spot", "position": [1, 1, 0], "direction": [1, -1, 0], "cutoff": 20},
                         {"type": "directional", "to_light": [1, 0, 0]}]}]})",
        R"({"a": {"value": 0}})");
    for (double a : {0.0, 90.0, -30.0}) {
        SCOPED_TRACE(testing::Message() << "a = " << a);
        const std::vector<float> parameters{float(a)};
        const std::vector<Light> lights = worldLights(s, parameters);
        ASSERT_EQ(lights.size(), 3u);
        expectNear(lights[0].toLight, glm::dvec3(0, 0, 1), 0.0);  // world space: untouched
        const glm::dmat4 m = T(0, 1, 0) * Ry(a) * S(1, 2, 1);
        expectNear(lights[1].position, glm::dvec3(m * glm::dvec4(1, 1, 0, 1)), 1e-6);
        expectNear(lights[1].direction, glm::normalize(glm::dmat3(m) * glm::dvec3(1, -1, 0)), 1e-6);
        expectNear(lights[2].toLight, glm::normalize(glm::dmat3(m) * glm::dvec3(1, 0, 0)), 1e-6);
    }
}

TEST(WorldLights, theEightLightLimitCountsTheNodesLightsWhereverTheyAre) {
    // 2 in lighting.lights, 3 on the root, 3 in a grandchild: 8, the limit, loads.
    const std::string point = R"({"type": "point", "position": [0, 1, 0]})";
    const std::string three = point + ", " + point + ", " + point;
    const std::string lighting = R"({"lights": [)" + point + ", " + point + "]}";
    const std::string root = R"({"lights": [)" + three + R"(], "children": [{"children": [{"lights": [)" + three + "]}]}]}";
    const Scene s = parse(lighting, root);
    EXPECT_EQ(worldLights(s, s.parameterValues()).size(), kMaxLights);
    // One more in a sibling branch is light 9, refused at load with its JSON path.
    const std::string nine = R"({"lights": [)" + three + R"(], "children": [{"children": [{"lights": [)" + three +
                             R"(]}]}, {"lights": [)" + point + "]}]}";
    try {
        (void)parse(lighting, nine);
        ADD_FAILURE() << "a ninth light loaded";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("root.children[1].lights[0]: at most 8 lights"), std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace vkphong::scene
