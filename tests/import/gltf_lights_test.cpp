// KHR_lights_punctual lights as node lights (docs/scene_format.md, "glTF lights"):
// lights.gltf (make_features.py) holds one of each type under transformed nodes. Each
// mapping against its closed form (Ld = color * intensity / pi, inverse square, cutoff =
// the outer cone, the exponent matching glTF's falloff at the cones' middle angle), the
// placement by the glTF nodes and the import's transform, the 8-light limit and the
// extension's JSON checks.
#include "scenefile/loader.h"
#include "scenefile/model_scene.h"
#include "scene/traverse.h"

#include "gltf_data.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <numbers>

namespace vkphong::import {
namespace {

using nlohmann::json;

// The model moved by (10, 0, 0) under the root, after `sceneLights` directional lights.
std::string sceneWith(int sceneLights, int imports = 1) {
    std::string lights;
    for (int i = 0; i < sceneLights; ++i) lights += std::string(i ? ", " : "") + R"({"type": "directional", "to_light": [0, 1, 0]})";
    std::string nodes;
    for (int i = 0; i < imports; ++i) {
        nodes += i ? ", " : "";
        nodes += R"({"transform": [{"translate": [10, 0, 0]}], "import": ")";
        nodes += test::gltfData("lights.gltf").string();
        nodes += "\"}";
    }
    std::string text = R"({"format": "vkphong-scene/1", "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]},
      "lighting": {"lights": [)";
    text += lights;
    text += R"(]}, "root": {"children": [)";
    text += nodes;
    text += "]}}";
    return text;
}

std::string errorOf(const std::string& text) {
    try {
        (void)scenefile::parseScene(text, "x.json");
    } catch (const SceneError& e) {
        return e.what();
    }
    return "(accepted)";
}

std::vector<scene::Light> worldOf(const scene::Scene& s) { return scene::worldLights(s, s.parameterValues()); }

void expectNear(glm::vec3 got, glm::vec3 want, float tolerance = 1e-5f) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], tolerance) << i;
}

TEST(GltfLights, aDirectionalLightShinesDownItsNodesMinusZWithLdColorTimesIntensityOverPi) {
    const std::vector<scene::Light> world = worldOf(scenefile::parseScene(sceneWith(0), "x.json"));
    ASSERT_EQ(world.size(), 3u);
    EXPECT_EQ(world[0].type, scene::Light::Type::Directional);
    expectNear(world[0].toLight, {0.0f, 1.0f, 0.0f});  // Rx(-90) turns -z to -y: towards it is +y
    expectNear(world[0].intensity, {1.0f, 0.5f, 0.25f});  // (1, 0.5, 0.25) * pi / pi
}

TEST(GltfLights, aPointLightSitsAtItsNodesOriginPlacedByEveryAncestorWithInverseSquareFalloff) {
    const std::vector<scene::Light> world = worldOf(scenefile::parseScene(sceneWith(0), "x.json"));
    ASSERT_EQ(world.size(), 3u);
    EXPECT_EQ(world[1].type, scene::Light::Type::Point);
    expectNear(world[1].position, {11.0f, 2.0f, 4.0f});  // (10, 0, 0) + (1, 2, 3) + (0, 0, 1)
    expectNear(world[1].intensity, glm::vec3(2.0f));     // 2 pi candela / pi
    EXPECT_EQ(world[1].attenuation, glm::vec3(0.0f, 0.0f, 1.0f));
}

TEST(GltfLights, aSpotsCutoffIsTheOuterConeAndItsExponentMatchesGltfsFalloffAtTheMiddleAngle) {
    const std::vector<scene::Light> world = worldOf(scenefile::parseScene(sceneWith(0), "x.json"));
    ASSERT_EQ(world.size(), 3u);
    const scene::Light& spot = world[2];
    EXPECT_EQ(spot.type, scene::Light::Type::Spot);
    expectNear(spot.position, {10.0f, 5.0f, 0.0f});
    expectNear(spot.direction, {0.0f, -1.0f, 0.0f});
    expectNear(spot.intensity, {2.0f, 4.0f, 4.0f});
    EXPECT_NEAR(spot.cutoff, 0.6 * 180.0 / std::numbers::pi, 1e-4);
    // glTF at the middle angle 0.4: t = (cos 0.4 - cos 0.6) / (cos 0.2 - cos 0.6), factor t^2.
    const double t = (std::cos(0.4) - std::cos(0.6)) / (std::cos(0.2) - std::cos(0.6));
    EXPECT_NEAR(std::pow(std::cos(0.4), double(spot.exponent)), t * t, 1e-5);
    EXPECT_GT(spot.exponent, 1.0f);
}

TEST(GltfLights, anIgnoredRangeIsWarnedAboutOnce) {
    const scene::Scene s = scenefile::parseScene(sceneWith(0), "x.json");
    int ranges = 0;
    for (const std::string& w : s.loadWarnings) ranges += w.find("1 light has a range: ignored") != std::string::npos;
    EXPECT_EQ(ranges, 1);
}

TEST(GltfLights, theModelsLightsCountTowardsTheEightLightLimitNamingTheGltfNode) {
    EXPECT_EQ(errorOf(sceneWith(5)), "(accepted)");  // 5 + 3 = 8
    const std::string message = errorOf(sceneWith(6));
    EXPECT_NE(message.find("lights.gltf: nodes[3].extensions.KHR_lights_punctual.light: at most 8 lights are "
                           "supported (the scene's and the models' together); this is light 9"),
              std::string::npos)
        << message;
    EXPECT_EQ(message.rfind("x.json: root.children[0].import: ", 0), 0u) << message;
}

TEST(GltfLights, eachImportOfTheSameFileCountsItsLightsAgain) {
    EXPECT_EQ(errorOf(sceneWith(0, 2)), "(accepted)");
    EXPECT_EQ(errorOf(sceneWith(0, 3)), "x.json: root.children[2].import: at most 8 lights are supported (the scene's "
                                        "and the models' together); this import brings the count to 9");
}

TEST(GltfLights, aModelViewedAloneIsLitByItsOwnLightsInsteadOfTheDefaultOnes) {
    const scene::Scene s = scenefile::sceneForModel(test::gltfData("lights.gltf"));
    EXPECT_TRUE(s.lights.empty());
    EXPECT_EQ(worldOf(s).size(), 3u);
    EXPECT_EQ(s.ambient, glm::vec3(0.2f));
}

class GltfLightChecks : public ::testing::Test {
protected:
    json doc = json::parse(std::ifstream(test::gltfData("lights.gltf")));
    test::TempDir dir;

    std::string errorOf(const json& d) const {
        const auto file = dir.write("model.gltf", d.dump());
        try {
            (void)scenefile::sceneForModel(file);
        } catch (const SceneError& e) {
            return e.what();
        }
        return "(accepted)";
    }
    std::string file() const { return (dir.path() / "model.gltf").string() + ": "; }
    json& light(int i) { return doc["extensions"]["KHR_lights_punctual"]["lights"][i]; }
};

TEST_F(GltfLightChecks, theFileAsWrittenIsAcceptedAndMayRequireTheExtension) {
    doc["extensionsRequired"] = {"KHR_lights_punctual"};
    EXPECT_EQ(errorOf(doc), "(accepted)");
}

TEST_F(GltfLightChecks, eachPropertysTypeAndRangeIsChecked) {
    const std::string at = "extensions.KHR_lights_punctual.lights[";
    json d = doc;
    d["extensions"]["KHR_lights_punctual"]["lights"][0]["type"] = "area";
    EXPECT_EQ(errorOf(d), file() + at + "0].type: expected \"directional\", \"point\" or \"spot\", got \"area\"");
    d = doc;
    d["extensions"]["KHR_lights_punctual"]["lights"][1]["intensity"] = "bright";
    EXPECT_EQ(errorOf(d), file() + at + "1].intensity: expected a number, got a string");
    d = doc;
    d["extensions"]["KHR_lights_punctual"]["lights"][1]["intensity"] = -1;
    EXPECT_EQ(errorOf(d), file() + at + "1].intensity: -1 is outside [0, 3.4e+38]");
    d = doc;
    d["extensions"]["KHR_lights_punctual"]["lights"][0]["color"] = {1, 2, 0};
    EXPECT_EQ(errorOf(d), file() + at + "0].color[1]: 2 is outside [0, 1]");
    d = doc;
    d["extensions"]["KHR_lights_punctual"]["lights"][1]["range"] = 0;
    EXPECT_EQ(errorOf(d), file() + at + "1].range: range must be greater than 0");
}

TEST_F(GltfLightChecks, aSpotNeedsItsConesWithTheOuterWiderThanTheInner) {
    const std::string at = "extensions.KHR_lights_punctual.lights[2]";
    json d = doc;
    d["extensions"]["KHR_lights_punctual"]["lights"][2].erase("spot");
    EXPECT_EQ(errorOf(d), file() + at + ": missing property \"spot\"");
    d = doc;
    d["extensions"]["KHR_lights_punctual"]["lights"][2]["spot"]["innerConeAngle"] = 0.7;
    EXPECT_EQ(errorOf(d), file() + at + ".spot: outerConeAngle 0.6 must be greater than innerConeAngle 0.7");
    d = doc;
    d["extensions"]["KHR_lights_punctual"]["lights"][2]["spot"]["outerConeAngle"] = 2;
    EXPECT_EQ(errorOf(d), file() + at + ".spot.outerConeAngle: 2 is outside [0, 1.5707963267948966]");
}

TEST_F(GltfLightChecks, aNodesLightIndexMustNameALight) {
    json d = doc;
    d["nodes"][0]["extensions"]["KHR_lights_punctual"]["light"] = 3;
    EXPECT_EQ(errorOf(d), file() + "nodes[0].extensions.KHR_lights_punctual.light: index 3 out of range (3 "
                                   "KHR_lights_punctual lights)");
    d = doc;
    d["nodes"][0]["extensions"]["KHR_lights_punctual"] = json::object();
    EXPECT_EQ(errorOf(d), file() + "nodes[0].extensions.KHR_lights_punctual: missing property \"light\"");
    d = doc;
    d["extensions"]["KHR_lights_punctual"]["lights"] = json::object();
    EXPECT_EQ(errorOf(d), file() + "extensions.KHR_lights_punctual.lights: expected an array, got an object");
}

}  // namespace
}  // namespace vkphong::import
