// Imported glTF models in scene files: world matrices against the product of the glTF
// ancestors' T * R * S, joints moving exactly the named part, the material mapping and
// overrides, glTF cameras, the default scene, input files, warnings and limits.
#include "scene/camera_fit.h"
#include "default_material.h"
#include "scenefile/loader.h"
#include "scene/model_camera.h"
#include "scenefile/model_scene.h"
#include "scenefile/transform_check.h"
#include "scene/traverse.h"

#include "gltf_data.h"
#include "scene_json.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace vkphong::import {
namespace {

using test::gltfData;
using test::Rx;
using test::Ry;
using test::Rz;
using test::S;
using test::T;

// A scene whose root holds `root`'s fields and a box beside it, with parameter theta.
std::string sceneText(const std::string& importNode, const std::string& camera = "") {
    return R"({"format": "vkphong-scene/1",
      "camera": )" + (camera.empty() ? R"({"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]})" : camera) + R"(,
      "parameters": {"theta": {"value": 0}},
      "materials": {"red": {"kd": [1, 0, 0]}},
      "root": {"children": [)" + importNode + R"(, {"name": "box", "geometry": [{"mesh": "box", "material": "red"}]}]}})";
}

std::string importing(const std::string& file, const std::string& extra = "") {
    return R"({"name": "model", "transform": [{"translate": [10, 0, 0]}], "import": ")" + gltfData(file).string() + "\"" +
           extra + "}";
}

scene::Scene parse(const std::string& text, scenefile::NodePaths* paths = nullptr) { return scenefile::parseScene(text, "x.json", {}, paths); }

std::string errorOfCamera(const scene::Scene& s, std::size_t index) {
    try {
        (void)scene::modelCamera(s, index, s.parameterValues(), scene::BoundingSphere{});
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

scene::DrawList drawsOf(const scene::Scene& s) {
    scene::MatrixStack stack;
    return scene::traverse(s, s.parameterValues(), stack);
}

// hierarchy.gltf's edges in closed form (make_features.py writes them).
const glm::dmat4 kBase = T(1, 2, 3) * Ry(90) * S(2, 2, 2);
const glm::dmat4 kArm = T(0, 1, 0) * Rz(30);
const glm::dmat4 kHand = T(0, 0.5, 0) * Rx(45) * S(1, 0.5, 1);
const glm::dmat4 kEye = T(0, 0, 5);

TEST(GltfScenes, theDefaultScenesNodesBecomeTheImportNodesChildrenWithTheirNames) {
    scenefile::NodePaths paths;
    const scene::Scene s = parse(sceneText(importing("hierarchy.gltf")), &paths);
    const scene::Node& model = s.root.children.at(0);
    ASSERT_EQ(model.children.size(), 1u);  // scene 1: "other" is only in scene 0
    const scene::Node& base = model.children[0];
    EXPECT_EQ(base.name, "base");
    ASSERT_EQ(base.children.size(), 1u);
    EXPECT_EQ(base.children[0].name, "arm");
    ASSERT_EQ(base.children[0].children.size(), 2u);
    EXPECT_EQ(base.children[0].children[0].name, "hand");
    EXPECT_EQ(base.children[0].children[1].name, "eye");
    EXPECT_EQ(paths.of({0, 0}).text(), "root.children[0].import.nodes[0]");
}

TEST(GltfScenes, anImportedNodesMatrixIsTheProductOfItsGltfAncestorsTRS) {
    const scene::Scene s = parse(sceneText(importing("hierarchy.gltf")));
    const scene::DrawList draws = drawsOf(s);
    ASSERT_EQ(draws.size(), 3u);  // arm's Plain, hand's Triangle, the box
    test::expectNear(draws[0].model, T(10, 0, 0) * kBase * kArm, 1e-5);
    test::expectNear(draws[1].model, T(10, 0, 0) * kBase * kArm * kHand, 1e-5);
    test::expectNear(draws[2].model, glm::dmat4(1.0), 0.0);
}

TEST(GltfScenes, aJointAppendsItsOperationsOnTheRightOfTheNamedNodesEdgeOnly) {
    scene::Scene s = parse(sceneText(importing("hierarchy.gltf", R"(, "joints": {"arm": [{"rotate": {"angle": "theta", "axis": [0, 0, 1]}}]})")));
    ASSERT_FALSE(scenefile::setParameter(s, "theta", 40.0f));
    const scene::DrawList draws = drawsOf(s);
    ASSERT_EQ(draws.size(), 3u);
    test::expectNear(draws[0].model, T(10, 0, 0) * kBase * kArm * Rz(40), 1e-5);
    test::expectNear(draws[1].model, T(10, 0, 0) * kBase * kArm * Rz(40) * kHand, 1e-5);
    test::expectNear(draws[2].model, glm::dmat4(1.0), 0.0);  // the box beside the model stays
}

TEST(GltfScenes, anUnknownJointNameIsRefusedListingTheModelsNodeNames) {
    EXPECT_EQ(test::errorOf(sceneText(importing("hierarchy.gltf", R"(, "joints": {"elbow": []})"))),
              "x.json: root.children[0].joints.elbow: no imported node is named \"elbow\" (nodes: base, arm, hand, eye)");
}

TEST(GltfScenes, anImportNodeTakesItsChildrenFromTheFileAlone) {
    EXPECT_EQ(test::errorOf(sceneText(importing("cube.glb", R"(, "children": [])"))),
              "x.json: root.children[0].children: unknown field (known: name, transform, geometry, lights, import, joints, materials, animation)");
}

TEST(GltfScenes, metallicRoughnessMapsToPhongAsDocumented) {
    const scene::Scene s = parse(sceneText(importing("hierarchy.gltf")));
    const scene::DrawList draws = drawsOf(s);
    const scene::Material& gold = s.materials.at(draws[1].material);
    EXPECT_EQ(gold.name, gltfData("hierarchy.gltf").string() + ":Gold");
    const glm::vec3 base(1.0f, 0.8f, 0.2f);  // metallic 1, roughness 0.5, emissive strength 2
    test::expectNear(gold.kd, base * 0.5f, 1e-6);
    test::expectNear(gold.ka, gold.kd, 0.0);
    test::expectNear(gold.ks, base, 1e-6);
    EXPECT_FLOAT_EQ(gold.shininess, 2.0f / (0.25f * 0.25f) - 2.0f);  // alpha = roughness^2
    test::expectNear(gold.ke, glm::vec3(0.2f, 0.4f, 0.6f), 1e-6);
    EXPECT_TRUE(s.meshes.at(draws[1].mesh).twoSided);  // doubleSided
    // A primitive without a material gets the default one and is one-sided.
    const scene::Material& plain = s.materials.at(draws[0].material);
    test::expectNear(plain.kd, defaultModelMaterial().kd, 0.0);
    EXPECT_EQ(plain.name, gltfData("hierarchy.gltf").string() + ":default");
    EXPECT_FALSE(s.meshes.at(draws[0].mesh).twoSided);
}

TEST(GltfScenes, aDielectricKeepsItsBaseColourAsDiffuseAndGetsF0AsSpecular) {
    const scene::Scene s = parse(sceneText(importing("cube.gltf")));  // assimp: base 0.6, metallic 0, roughness 1
    const scene::Material& m = s.materials.at(drawsOf(s).at(0).material);
    test::expectNear(m.kd, glm::vec3(0.6f), 1e-6);
    test::expectNear(m.ks, glm::vec3(0.04f), 1e-6);
    EXPECT_FLOAT_EQ(m.shininess, 0.0f);
}

TEST(GltfScenes, theSceneMayReplaceAnImportedMaterialByNameOrOverrideItsFields) {
    const scene::Scene named = parse(sceneText(importing("hierarchy.gltf", R"(, "materials": {"Gold": "red"})")));
    EXPECT_EQ(named.materials.at(drawsOf(named)[1].material).name, "red");
    const scene::Scene fields = parse(sceneText(importing("hierarchy.gltf", R"(, "materials": {"Gold": {"kd": [0, 0, 1]}, "default": {"ke": [0.5, 0.5, 0.5]}})")));
    const scene::DrawList draws = drawsOf(fields);
    const scene::Material& gold = fields.materials.at(draws[1].material);
    test::expectNear(gold.kd, glm::vec3(0, 0, 1), 0.0);
    test::expectNear(gold.ka, glm::vec3(0, 0, 1), 0.0);  // ka follows kd unless given
    test::expectNear(gold.ks, glm::vec3(1.0f, 0.8f, 0.2f), 1e-6);  // the rest as imported
    test::expectNear(fields.materials.at(draws[0].material).ke, glm::vec3(0.5f), 0.0);
}

TEST(GltfScenes, overridesNamingNoMaterialOrAnUnknownSceneMaterialAreRefused) {
    EXPECT_EQ(test::errorOf(sceneText(importing("hierarchy.gltf", R"(, "materials": {"Silver": "red"})"))),
              "x.json: root.children[0].materials.Silver: the model has no material \"Silver\" (materials: Gold, default)");
    EXPECT_EQ(test::errorOf(sceneText(importing("hierarchy.gltf", R"(, "materials": {"Gold": "blue"})"))),
              "x.json: root.children[0].materials.Gold: unknown material \"blue\"");
    // Imported materials cannot be named by the scene's own geometry.
    EXPECT_EQ(test::errorOf(test::replaced(sceneText(importing("hierarchy.gltf")), R"("material": "red")",
                                     R"("material": "Gold")")),
              "x.json: root.children[1].geometry[0].material: unknown material \"Gold\"");
}

TEST(GltfScenes, aGltfCameraIsPlacedByItsNodesWorldMatrix) {
    const scene::Scene s = parse(sceneText(importing("hierarchy.gltf"), R"({"gltf": 0})"));
    const glm::dmat4 world = T(10, 0, 0) * kBase * kArm * kEye;
    test::expectNear(s.camera.eye, glm::dvec3(world * glm::dvec4(0, 0, 0, 1)), 1e-4);
    const glm::dvec3 forward = glm::normalize(glm::dmat3(world) * glm::dvec3(0, 0, -1));
    test::expectNear(glm::normalize(glm::dvec3(s.camera.center - s.camera.eye)), forward, 1e-5);
    test::expectNear(s.camera.up, glm::normalize(glm::dmat3(world) * glm::dvec3(0, 1, 0)), 1e-5);
    EXPECT_NEAR(s.camera.fovy, 0.8 * 180.0 / 3.14159265358979, 1e-4);
    EXPECT_FLOAT_EQ(s.camera.near, 0.05f);
    EXPECT_FLOAT_EQ(s.camera.far, 50.0f);
}

TEST(GltfScenes, aGltfCameraTheModelLacksIsRefused) {
    EXPECT_EQ(test::errorOf(sceneText(importing("hierarchy.gltf"), R"({"gltf": 1})")),
              "x.json: camera.gltf: camera 1 out of range (the first imported model has 1 camera)");
    EXPECT_EQ(test::errorOf(sceneText(R"({"name": "none"})", R"({"gltf": 0})")),
              "x.json: camera.gltf: no model is imported, so there is no glTF camera");
}

// A model file given alone keeps its cameras, their paths from the root, for
// --gltf-camera: the same placement without the scene's T(10, 0, 0).
TEST(GltfScenes, aModelFileAloneKeepsItsCamerasPlacedByTheirNodes) {
    const scene::Scene s = scenefile::sceneForModel(gltfData("hierarchy.gltf"));
    ASSERT_TRUE(s.modelCameras.has_value());
    ASSERT_EQ(s.modelCameras->size(), 1u);
    const scene::BoundingSphere drawn = scene::drawnBounds(s, {}).value();
    const scene::Camera c = scene::modelCamera(s, 0, {}, drawn);
    const glm::dmat4 world = kBase * kArm * kEye;
    test::expectNear(c.eye, glm::dvec3(world * glm::dvec4(0, 0, 0, 1)), 1e-4);
    const glm::dvec3 forward = glm::normalize(glm::dmat3(world) * glm::dvec3(0, 0, -1));
    test::expectNear(glm::normalize(glm::dvec3(c.center - c.eye)), forward, 1e-5);
    test::expectNear(c.up, glm::normalize(glm::dmat3(world) * glm::dvec3(0, 1, 0)), 1e-5);
    EXPECT_FLOAT_EQ(c.far, 50.0f);
    EXPECT_EQ(errorOfCamera(s, 1), "camera 1 out of range (the first imported model has 1 camera)");
    // An OBJ has no cameras; a scene that imports nothing has no model at all.
    EXPECT_EQ(errorOfCamera(scenefile::sceneForModel(gltfData("cube.obj")), 0),
              "camera 0 out of range (the first imported model has no cameras)");
    EXPECT_EQ(errorOfCamera(parse(sceneText(R"({"name": "none"})")), 0),
              "no model is imported, so there is no glTF camera");
}

// Placed at the values it is given: a joint above the camera's node turns the camera.
TEST(GltfScenes, aModelCameraFollowsTheJointsAtTheGivenValues) {
    const scene::Scene s = parse(sceneText(importing("hierarchy.gltf", R"(, "joints": {"arm": [{"rotate": {"angle": "theta", "axis": [0, 0, 1]}}]})")));
    const scene::BoundingSphere drawn = scene::drawnBounds(s, s.parameterValues()).value();
    const std::vector<float> theta{40.0f};
    const scene::Camera c = scene::modelCamera(s, 0, theta, drawn);
    const glm::dmat4 world = T(10, 0, 0) * kBase * kArm * Rz(40) * kEye;
    test::expectNear(c.eye, glm::dvec3(world * glm::dvec4(0, 0, 0, 1)), 1e-4);
    test::expectNear(c.up, glm::normalize(glm::dmat3(world) * glm::dvec3(0, 1, 0)), 1e-5);
}

TEST(GltfScenes, inputFilesListTheModelAndItsBuffersOnceEach) {
    const test::TempDir dir;
    const auto file = dir.write("scene.json", sceneText(importing("cube.gltf") + ", " + importing("cube.gltf")));
    scenefile::NodePaths paths;
    const scene::Scene s = scenefile::loadScene(file, {}, &paths);
    EXPECT_EQ(s.inputFiles, (std::vector<std::filesystem::path>{file, gltfData("cube.gltf"), gltfData("cube_0.bin")}));
    EXPECT_EQ(s.meshes.size(), 2u);  // the box and the cube, read once for both imports
    // The second import's nodes have JSON paths of their own.
    EXPECT_EQ(paths.of({1, 0}).text(), "root.children[1].import.nodes[0]");
}

// Each import's textures follow the scene's: every map of the second import points past
// the first's one texture.
TEST(GltfScenes, everyMapOfASecondImportPointsAtItsOwnTextures) {
    const scene::Scene s = parse(sceneText(importing("textured_quad.gltf") + ", " + importing("material_maps.gltf")));
    ASSERT_EQ(s.textures.size(), 5u);
    const auto maps = std::find_if(s.materials.begin(), s.materials.end(), [](const scene::Material& m) {
        return m.name.ends_with(":Maps");
    });
    ASSERT_NE(maps, s.materials.end());
    EXPECT_EQ(maps->texture->texture, 1u);  // material_maps.gltf's own 0..3, after textured_quad.gltf's one
    EXPECT_EQ(maps->emissiveMap->texture, 2u);
    EXPECT_EQ(maps->occlusionMap->texture, 3u);
    EXPECT_EQ(maps->normalMap->texture, 4u);
    EXPECT_EQ(maps->metallicRoughness->map.texture, 4u);
}

TEST(GltfScenes, importWarningsNameTheSceneFileAndTheImport) {
    const scene::Scene s = parse(sceneText(importing("material_maps.gltf")));
    EXPECT_EQ(s.loadWarnings, std::vector<std::string>{"x.json: root.children[0].import: " +
                                                       gltfData("material_maps.gltf").string() +
                                                       ": extension KHR_materials_clearcoat is not supported: ignored "
                                                       "(drawn as without it)"});
}

TEST(GltfScenes, aSingularImportedTransformIsWarnedWithTheGltfNodesPath) {
    scenefile::NodePaths paths;
    scene::Scene s = parse(sceneText(importing("hierarchy.gltf", R"(, "joints": {"hand": [{"scale": [1, "theta", 1]}]})")), &paths);
    EXPECT_EQ(scenefile::singularTransformWarnings(s, paths, s.parameterValues()),
              std::vector<std::string>{"x.json: root.children[0].import.nodes[2].transform[3].scale: singular transform "
                                       "(determinant 0): geometry below is flat"});
}

TEST(GltfScenes, importedNodesGeometryAndTrianglesCountTowardTheLimits) {
    const std::string text = sceneText(importing("hierarchy.gltf"));
    const std::string prefix = "x.json: root.children[0].import: " + gltfData("hierarchy.gltf").string() + ": ";
    const auto errorWith = [&](const scene::Limits& limits) {
        try {
            (void)scenefile::parseScene(text, "x.json", limits);
        } catch (const SceneError& e) {
            return std::string(e.what());
        }
        return std::string("(accepted)");
    };
    scene::Limits nodes;
    nodes.nodes = 4;  // root, model, base, arm: hand is one too many
    EXPECT_EQ(errorWith(nodes), prefix + "nodes[2]: at most 4 nodes are supported");
    scene::Limits geometry;
    geometry.geometry = 1;
    EXPECT_EQ(errorWith(geometry), prefix + "meshes[0].primitives[0]: at most 1 geometry items are supported");
    scene::Limits triangles;
    triangles.meshTriangles = 1;
    EXPECT_EQ(errorWith(triangles), prefix + "meshes[0].primitives[0]: at most 1 triangles per model file are supported, got 2 with this primitive");
}

}  // namespace
}  // namespace vkphong::import
