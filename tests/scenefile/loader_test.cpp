// The scene file contract (docs/scene_format.md): every field read back, every kind of bad
// input refused with "FILE: JSON.PATH: what is wrong", and the --set helpers.
#include "scenefile/loader.h"

#include "scene_json.h"
#include "test_util.h"

#include <cmath>

namespace vkphong::scenefile {
namespace {

using test::errorOf;
using test::expectNear;
using test::replaced;
using test::withRoot;

// Everything the contract defines, and the project's additions (ks, shininess, the
// curved meshes, comments), each set to a value that is not its default.
constexpr const char* kFullScene = R"({
  "format": "vkphong-scene/1",
  "_note": "keys starting with an underscore are comments",
  "camera": { "eye": [6, 5, 9], "center": [0, 2, 0], "up": [0, 1, 0],
              "fovy": 40, "near": 0.5, "far": 50 },
  "background": [0.1, 0.2, 0.3],
  "lighting": { "ambient": [0.25, 0.5, 0.75],
                "lights": [ { "type": "directional", "to_light": [1, 2, 2],
                              "intensity": [0.8, 0.7, 0.6] },
                            { "type": "directional", "to_light": [0, 0, -3] } ] },
  "parameters": { "theta": { "value": 30, "min": -180, "max": 180 },
                  "h1": { "value": 1.5 },
                  "alpha": { "value": 0.25, "min": 0, "comment": "only a lower bound" },
                  "_units": "comment keys are skipped among names too" },
  "materials": { "red": { "ke": [0.1, 0, 0], "ka": [0.3, 0.1, 0.1], "kd": [0.8, 0.2, 0.2] },
                 "shiny": { "kd": [0.5, 0.5, 0.5], "ks": [1, 0.9, 0.8], "shininess": 32 },
                 "blank": {}, "comment": "not a material" },
  "root": {
    "name": "base",
    "comment": "a comment key is allowed anywhere",
    "transform": [ { "rotate": { "angle": "theta", "axis": [0, 1, 0] } } ],
    "geometry": [ { "mesh": "box", "material": "red",
                    "transform": [ { "scale": [2, "h1", 2], "_why": "wide base" } ] },
                  { "mesh": { "obj": "meshes/tri.obj" }, "material": "shiny" } ],
    "children": [
      { "name": "arm",
        "transform": [ { "translate": [0, "-h1", 0] },
                       { "matrix": [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  4, 5, 6, 1] },
                       { "rotate": { "angle": -12.5, "axis": ["alpha", 0, 1] } } ],
        "geometry": [ { "mesh": "box", "material": "blank" },
                      { "mesh": "sphere", "material": "red" },
                      { "mesh": { "obj": "meshes/tri.obj" }, "material": "red" } ] },
      { "geometry": [ { "mesh": "cylinder", "material": "red" }, { "mesh": "plane", "material": "red" } ] }
    ]
  }
})";

constexpr const char* kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

scene::Scene loadFullScene(const test::TempDir& dir) {
    dir.write("meshes/tri.obj", kTriangleObj);
    return loadScene(dir.write("scene.json", kFullScene));
}

void expectLiteral(const scene::Value& v, float number) {
    EXPECT_FALSE(v.parameter.has_value());
    EXPECT_EQ(v.number, number);
}

void expectParameter(const scene::Value& v, std::uint32_t index, bool negate) {
    ASSERT_TRUE(v.parameter.has_value());
    EXPECT_EQ(*v.parameter, index);
    EXPECT_EQ(v.negate, negate);
}

TEST(LoadScene, readsTheCamera) {
    const test::TempDir dir;
    const scene::Camera c = loadFullScene(dir).camera;
    EXPECT_TRUE(c.eye == glm::vec3(6, 5, 9));
    EXPECT_TRUE(c.center == glm::vec3(0, 2, 0));
    EXPECT_TRUE(c.up == glm::vec3(0, 1, 0));
    EXPECT_EQ(c.fovy, 40.0f);
    EXPECT_EQ(c.near, 0.5f);
    EXPECT_EQ(c.far, 50.0f);
}

TEST(LoadScene, readsBackgroundAmbientAndNormalisesLights) {
    const test::TempDir dir;
    const scene::Scene s = loadFullScene(dir);
    expectNear(s.background, glm::dvec3(0.1, 0.2, 0.3), 1e-7);
    expectNear(s.ambient, glm::dvec3(0.25, 0.5, 0.75), 1e-7);
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_EQ(s.lights[0].type, scene::Light::Type::Directional);
    expectNear(s.lights[0].toLight, glm::dvec3(1.0 / 3, 2.0 / 3, 2.0 / 3), 1e-6);
    expectNear(s.lights[0].intensity, glm::dvec3(0.8, 0.7, 0.6), 1e-7);
    expectNear(s.lights[1].toLight, glm::dvec3(0, 0, -1), 1e-7);
    EXPECT_TRUE(s.lights[1].intensity == glm::vec3(1.0f)) << "intensity defaults to 1";
}

// docs/scene_format.md, "Colour encoding": linear unless the file says srgb.
TEST(LoadScene, readsTheColourEncodingLinearByDefault) {
    const std::string root = R"({"name": "r"})";
    EXPECT_EQ(parseScene(withRoot(root), "x.json").color, scene::ColorEncoding::Linear);
    EXPECT_EQ(parseScene(withRoot(root, R"("color": "srgb",)"), "x.json").color, scene::ColorEncoding::Srgb);
    EXPECT_EQ(parseScene(withRoot(root, R"("color": "linear",)"), "x.json").color, scene::ColorEncoding::Linear);
    EXPECT_EQ(errorOf(withRoot(root, R"("color": "gamma",)")),
              "x.json: color: unknown colour encoding \"gamma\" (supported: linear, srgb)");
    EXPECT_EQ(errorOf(withRoot(root, R"("color": 1,)")), "x.json: color: expected a string, got a number");
}

TEST(LoadScene, readsParametersInFileOrderWithMinAndMax) {
    const test::TempDir dir;
    const scene::Scene s = loadFullScene(dir);
    ASSERT_EQ(s.parameters.size(), 3u);
    EXPECT_EQ(s.parameters[0].name, "theta");
    EXPECT_EQ(s.parameters[0].value, 30.0f);
    EXPECT_EQ(s.parameters[0].min, -180.0f);
    EXPECT_EQ(s.parameters[0].max, 180.0f);
    EXPECT_EQ(s.parameters[1].name, "h1");
    EXPECT_EQ(s.parameters[1].value, 1.5f);
    EXPECT_FALSE(s.parameters[1].min.has_value());
    EXPECT_FALSE(s.parameters[1].max.has_value());
    EXPECT_EQ(s.parameters[2].name, "alpha");
    EXPECT_EQ(s.parameters[2].min, 0.0f);
    EXPECT_FALSE(s.parameters[2].max.has_value());
    EXPECT_EQ(s.parameterValues(), (std::vector<float>{30.0f, 1.5f, 0.25f}));
}

TEST(LoadScene, readsMaterialsInFileOrderWithDefaults) {
    const test::TempDir dir;
    const scene::Scene s = loadFullScene(dir);
    ASSERT_EQ(s.materials.size(), 3u);
    const scene::Material& red = s.materials[0];
    EXPECT_EQ(red.name, "red");
    expectNear(red.ke, glm::dvec3(0.1, 0, 0), 1e-7);
    expectNear(red.ka, glm::dvec3(0.3, 0.1, 0.1), 1e-7);
    expectNear(red.kd, glm::dvec3(0.8, 0.2, 0.2), 1e-7);
    EXPECT_TRUE(red.ks == glm::vec3(0.0f));
    EXPECT_EQ(red.shininess, 1.0f);
    const scene::Material& shiny = s.materials[1];
    EXPECT_EQ(shiny.name, "shiny");
    EXPECT_TRUE(shiny.ke == glm::vec3(0.0f) && shiny.ka == glm::vec3(0.0f));
    expectNear(shiny.ks, glm::dvec3(1, 0.9, 0.8), 1e-7);
    EXPECT_EQ(shiny.shininess, 32.0f);
    const scene::Material& blank = s.materials[2];
    EXPECT_EQ(blank.name, "blank");
    EXPECT_TRUE(blank.ke == glm::vec3(0.0f) && blank.ka == glm::vec3(0.0f) && blank.kd == glm::vec3(0.0f));
}

TEST(LoadScene, readsEveryKindOfTransformOpAndValue) {
    const test::TempDir dir;
    const scene::Scene s = loadFullScene(dir);
    EXPECT_EQ(s.root.name, "base");
    ASSERT_EQ(s.root.transform.size(), 1u);
    const scene::TransformOp& rotate = s.root.transform[0];
    EXPECT_EQ(rotate.kind, scene::TransformOp::Kind::Rotate);
    expectParameter(rotate.angle, 0, false);
    expectLiteral(rotate.vector[0], 0);
    expectLiteral(rotate.vector[1], 1);
    expectLiteral(rotate.vector[2], 0);

    const scene::TransformOp& scale = s.root.geometry.at(0).transform.at(0);
    EXPECT_EQ(scale.kind, scene::TransformOp::Kind::Scale);
    expectLiteral(scale.vector[0], 2);
    expectParameter(scale.vector[1], 1, false);

    const scene::Node& arm = s.root.children.at(0);
    EXPECT_EQ(arm.name, "arm");
    ASSERT_EQ(arm.transform.size(), 3u);
    EXPECT_EQ(arm.transform[0].kind, scene::TransformOp::Kind::Translate);
    expectParameter(arm.transform[0].vector[1], 1, true);  // "-h1"
    EXPECT_EQ(arm.transform[1].kind, scene::TransformOp::Kind::Matrix);
    for (std::size_t i = 0; i < 16; ++i) {
        const float expected = i == 12 ? 4.0f : i == 13 ? 5.0f : i == 14 ? 6.0f : (i % 5 == 0 ? 1.0f : 0.0f);
        expectLiteral(arm.transform[1].matrix[i], expected);
    }
    expectLiteral(arm.transform[2].angle, -12.5f);
    expectParameter(arm.transform[2].vector[0], 2, false);
    EXPECT_TRUE(s.root.children.at(1).name.empty()) << "name is optional";
}

TEST(LoadScene, listsEachDistinctMeshOnceInFirstUseOrderIncludingObj) {
    const test::TempDir dir;
    const scene::Scene s = loadFullScene(dir);
    EXPECT_EQ(s.meshNames, (std::vector<std::string>{"box", "meshes/tri.obj", "sphere", "cylinder", "plane"}));
    ASSERT_EQ(s.meshes.size(), 5u);
    EXPECT_EQ(s.meshes[0].vertices.size(), 24u);
    EXPECT_EQ(s.meshes[1].indices.size(), 3u) << "the OBJ triangle, relative to the scene file";
    EXPECT_TRUE(s.meshes[4].twoSided);
    const scene::Node& root = s.root;
    EXPECT_EQ(root.geometry[0].mesh, 0u);
    EXPECT_EQ(root.geometry[0].material, 0u);
    EXPECT_EQ(root.geometry[1].mesh, 1u);
    EXPECT_EQ(root.geometry[1].material, 1u);
    const scene::Node& arm = root.children[0];
    EXPECT_EQ(arm.geometry[0].mesh, 0u) << "box again: the same mesh";
    EXPECT_EQ(arm.geometry[0].material, 2u);
    EXPECT_EQ(arm.geometry[1].mesh, 2u);
    EXPECT_EQ(arm.geometry[2].mesh, 1u) << "the same OBJ again";
    EXPECT_EQ(root.children[1].geometry[0].mesh, 3u);
    EXPECT_EQ(root.children[1].geometry[1].mesh, 4u);
}

TEST(LoadScene, minimalSceneGetsTheDocumentedDefaults) {
    const scene::Scene s = parseScene(R"({"format": "vkphong-scene/1",
        "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]}, "root": {}})", "min.json");
    EXPECT_EQ(s.camera.fovy, 45.0f);
    EXPECT_EQ(s.camera.near, 0.1f);
    EXPECT_EQ(s.camera.far, 100.0f);
    EXPECT_TRUE(s.background == glm::vec3(0.0f));
    EXPECT_TRUE(s.ambient == glm::vec3(0.0f));
    EXPECT_TRUE(s.lights.empty() && s.parameters.empty() && s.materials.empty() && s.meshes.empty());
    EXPECT_TRUE(s.root.transform.empty() && s.root.geometry.empty() && s.root.children.empty());
}

std::string withCamera(const std::string& camera) {
    return R"({"format": "vkphong-scene/1", "camera": )" + camera + R"(, "root": {}})";
}

std::string withLight(const std::string& light, const std::string& root = "{}") {
    return withRoot(root, R"("lighting": {"lights": [)" + light + "]},");
}

struct BadScene {
    const char* what;
    std::string json;
    std::string message;
};

std::vector<BadScene> badScenes() {
    return {
        {"missing top-level field", R"({"format": "vkphong-scene/1", "root": {}})", R"(x.json: missing field "camera")"},
        {"missing nested field", withCamera(R"({"center": [0, 0, 0], "up": [0, 1, 0]})"), R"(x.json: camera: missing field "eye")"},
        {"missing root", R"({"format": "vkphong-scene/1", "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]}})",
         R"(x.json: missing field "root")"},
        {"wrong type", withRoot("{}", R"("lighting": {"ambient": "grey"},)"), "x.json: lighting.ambient: expected 3 numbers, got a string"},
        {"wrong type in a material", replaced(withRoot("{}"), R"([1, 0, 0])", R"("red")"),
         "x.json: materials.red.kd: expected 3 numbers, got a string"},
        {"wrong length", withCamera(R"({"eye": [0, 5], "center": [0, 0, 0], "up": [0, 1, 0]})"),
         "x.json: camera.eye: expected 3 numbers, got an array of 2"},
        {"wrong element type", withCamera(R"({"eye": [0, "a", 5], "center": [0, 0, 0], "up": [0, 1, 0]})"),
         "x.json: camera.eye[1]: expected a number, got a string"},
        {"top level not an object", "[1]", "x.json: expected an object, got an array of 1"},
        {"children not an array", withRoot(R"({"children": {}})"), "x.json: root.children: expected an array, got an object"},
        {"unknown mesh", withRoot(R"({"geometry": [{"mesh": "cube", "material": "red"}]})"),
         R"(x.json: root.geometry[0].mesh: unknown mesh "cube" (built-in: box, plane, sphere, cylinder, or {"obj": path}))"},
        {"mesh of the wrong type", withRoot(R"({"geometry": [{"mesh": 3, "material": "red"}]})"),
         R"(x.json: root.geometry[0].mesh: expected a mesh name or {"obj": path}, got a number)"},
        {"more lights than the renderer has", withLight(R"({"type": "directional", "to_light": [0, 0, 1]}, {"type": "directional", "to_light": [0, 0, 1]}, {"type": "directional", "to_light": [0, 0, 1]}, {"type": "directional", "to_light": [0, 0, 1]}, {"type": "directional", "to_light": [0, 0, 1]}, {"type": "directional", "to_light": [0, 0, 1]}, {"type": "directional", "to_light": [0, 0, 1]}, {"type": "directional", "to_light": [0, 0, 1]}, {"type": "directional", "to_light": [0, 0, 1]})"),
         "x.json: lighting.lights[8]: at most 8 lights are supported (lighting.lights and the nodes' lights together); "
         "this is light 9"},
        {"more lights with the nodes' lamps", withLight(R"({"type": "point", "position": [0, 1, 0]}, {"type": "point", "position": [0, 1, 0]}, {"type": "point", "position": [0, 1, 0]}, {"type": "point", "position": [0, 1, 0]}, {"type": "point", "position": [0, 1, 0]}, {"type": "point", "position": [0, 1, 0]}, {"type": "point", "position": [0, 1, 0]})",
                                                        R"({"children": [{"lights": [{"type": "point", "position": [0, 0, 0]}, {"type": "spot", "position": [0, 0, 0], "direction": [0, -1, 0], "cutoff": 30}]}]})"),
         "x.json: root.children[0].lights[1]: at most 8 lights are supported (lighting.lights and the nodes' lights "
         "together); this is light 9"},
        {"unknown material", withRoot(R"({"geometry": [{"mesh": "box", "material": "blue"}]})"),
         R"(x.json: root.geometry[0].material: unknown material "blue")"},
        {"unknown parameter", withRoot(R"({"transform": [{"translate": [0, "-h9", 0]}]})"),
         R"(x.json: root.transform[0].translate[1]: unknown parameter "h9" (parameters: h1, theta))"},
        {"value of the wrong type", withRoot(R"({"transform": [{"translate": [true, 0, 0]}]})"),
         "x.json: root.transform[0].translate[0]: expected a number or a parameter name, got a boolean"},
        {"zero axis", withRoot(R"({"children": [{}, {"transform": [{"rotate": {"angle": 30, "axis": [0, 0, 0]}}]}]})"),
         "x.json: root.children[1].transform[0].rotate.axis: axis must not be zero"},
        {"rotate without angle", withRoot(R"({"transform": [{"rotate": {"axis": [0, 1, 0]}}]})"),
         R"(x.json: root.transform[0].rotate: missing field "angle")"},
        {"two ops in one object", withRoot(R"({"transform": [{"translate": [0, 1, 0], "scale": [1, 1, 1]}]})"),
         "x.json: root.transform[0]: expected exactly one of translate, rotate, scale, matrix; got translate, scale"},
        {"no op in the object", withRoot(R"({"transform": [{"_note": "empty"}]})"),
         "x.json: root.transform[0]: expected exactly one of translate, rotate, scale, matrix; got none"},
        {"unknown op", withRoot(R"({"transform": [{"translat": [0, 1, 0]}]})"),
         "x.json: root.transform[0].translat: unknown transform (expected translate, rotate, scale or matrix)"},
        {"short matrix", withRoot(R"({"transform": [{"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0]}]})"),
         "x.json: root.transform[0].matrix: expected 16 values (a column-major 4x4 matrix), got an array of 15"},
        {"number too large for a float", withRoot(R"({"transform": [{"translate": [1e39, 0, 0]}]})"),
         "x.json: root.transform[0].translate[0]: number 1e+39 is too large for a float"},
        {"bad format string", R"({"format": "vkphong-scene/2", "camera": {}, "root": {}})",
         R"(x.json: format: unsupported format "vkphong-scene/2" (expected "vkphong-scene/1"))"},
        {"format of the wrong type", R"({"format": 1, "camera": {}, "root": {}})", "x.json: format: expected a string, got a number"},
        {"unknown top-level key", withRoot("{}", R"("materail": {},)"),
         "x.json: materail: unknown field (known: format, color, camera, background, lighting, parameters, materials, animation, root)"},
        {"unknown nested key", withRoot(R"({"geometry": [{"mesh": "box", "materail": "red"}]})"),
         "x.json: root.geometry[0].materail: unknown field (known: mesh, material, transform)"},
        {"colour above 1", withRoot("{}", R"("background": [0, 1.5, 0],)"),
         "x.json: background[1]: colour component must be in [0, 1], got 1.5"},
        {"negative intensity", withLight(R"({"type": "directional", "to_light": [0, 1, 0], "intensity": [0.5, 0.5, -0.1]})"),
         "x.json: lighting.lights[0].intensity[2]: intensity must not be negative, got -0.1"},
        {"non-number intensity", withLight(R"({"type": "point", "position": [0, 1, 0], "intensity": [3, "a", 3]})"),
         "x.json: lighting.lights[0].intensity[1]: expected a number, got a string"},
        {"point light without position", withLight(R"({"type": "point", "intensity": [3, 3, 3]})"),
         R"(x.json: lighting.lights[0]: missing field "position")"},
        {"negative attenuation", withLight(R"({"type": "point", "position": [0, 1, 0], "attenuation": [1, -0.5, 0]})"),
         "x.json: lighting.lights[0].attenuation[1]: attenuation must not be negative, got -0.5"},
        {"all-zero attenuation", withLight(R"({"type": "point", "position": [0, 1, 0], "attenuation": [0, 0, 0]})"),
         "x.json: lighting.lights[0].attenuation: attenuation must not be all zero (att = 1 / (k0 + k1 d + k2 d^2))"},
        {"short attenuation", withLight(R"({"type": "point", "position": [0, 1, 0], "attenuation": [1, 0]})"),
         "x.json: lighting.lights[0].attenuation: expected 3 numbers (k0, k1, k2), got an array of 2"},
        {"spot without cutoff", withLight(R"({"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0]})"),
         R"(x.json: lighting.lights[0]: missing field "cutoff")"},
        {"cutoff above 90", withLight(R"({"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0], "cutoff": 91})"),
         "x.json: lighting.lights[0].cutoff: cutoff must be in [0, 90] degrees, or 180 for no cone, got 91"},
        {"negative cutoff", withLight(R"({"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0], "cutoff": -1})"),
         "x.json: lighting.lights[0].cutoff: cutoff must be in [0, 90] degrees, or 180 for no cone, got -1"},
        {"zero spot direction", withLight(R"({"type": "spot", "position": [0, 1, 0], "direction": [0, 0, 0], "cutoff": 30})"),
         "x.json: lighting.lights[0].direction: direction must not be zero"},
        {"exponent above 128", withLight(R"({"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0], "cutoff": 30, "exponent": 129})"),
         "x.json: lighting.lights[0].exponent: exponent must be in [0, 128], got 129"},
        {"a spot's field on a point light", withLight(R"({"type": "point", "position": [0, 1, 0], "cutoff": 30})"),
         "x.json: lighting.lights[0].cutoff: unknown field (known: type, position, intensity, attenuation)"},
        {"negative ambient", withRoot("{}", R"("lighting": {"ambient": [0, -1, 0]},)"),
         "x.json: lighting.ambient[1]: intensity must not be negative, got -1"},
        {"a node's light with a bad type", withRoot(R"({"lights": [{"type": "area"}]})"),
         R"(x.json: root.lights[0].type: unknown light type "area" (supported: directional, point, spot))"},
        {"zero light direction", withLight(R"({"type": "directional", "to_light": [0, 0, 0]})"),
         "x.json: lighting.lights[0].to_light: direction must not be zero"},
        {"unknown light type", withLight(R"({"type": "area", "to_light": [0, 1, 0]})"),
         R"(x.json: lighting.lights[0].type: unknown light type "area" (supported: directional, point, spot))"},
        {"parameter value below min", replaced(withRoot("{}"), R"("value": 30)", R"("value": -90.5)"),
         "x.json: parameters.theta.value: value -90.5 is below min -90"},
        {"parameter value above max", replaced(withRoot("{}"), R"("value": 30)", R"("value": 91)"),
         "x.json: parameters.theta.value: value 91 is above max 90"},
        {"parameter min above max", replaced(withRoot("{}"), R"("min": -90)", R"("min": 100)"),
         "x.json: parameters.theta.min: min 100 is greater than max 90"},
        {"parameter without value", replaced(withRoot("{}"), R"("value": 1)", R"("max": 1)"),
         R"(x.json: parameters.h1: missing field "value")"},
        {"parameter name with a minus", replaced(withRoot("{}"), R"("h1")", R"("-x")"),
         R"(x.json: parameters.-x: a parameter name must not be empty, start with "-" or contain "=")"},
        {"negative shininess", replaced(withRoot("{}"), R"("kd": [1, 0, 0])", R"("shininess": -2)"),
         "x.json: materials.red.shininess: shininess must not be negative"},
        {"eye at center", withCamera(R"({"eye": [1, 2, 3], "center": [1, 2, 3], "up": [0, 1, 0]})"),
         "x.json: camera.center: center must differ from eye"},
        {"up along the view", withCamera(R"({"eye": [0, 5, 0], "center": [0, 0, 0], "up": [0, 2, 0]})"),
         "x.json: camera.up: up must be non-zero and not parallel to the view direction"},
        {"fovy out of range", withCamera(R"({"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0], "fovy": 180})"),
         "x.json: camera.fovy: fovy must be in (0, 180) degrees"},
        {"far before near", withCamera(R"({"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0], "near": 200})"),
         "x.json: camera: far (100) must be greater than near (200)"},
    };
}

TEST(LoadSceneErrors, everyErrorNamesFileJsonPathAndWhatIsWrong) {
    for (const BadScene& bad : badScenes()) {
        EXPECT_EQ(errorOf(bad.json), bad.message) << bad.what << "\n" << bad.json;
    }
}

TEST(LoadSceneErrors, syntaxErrorGivesLineAndColumn) {
    const std::string message = errorOf("{\n  \"format\": \"vkphong-scene/1\",\n  camera: {}\n}");
    EXPECT_EQ(message.rfind("x.json:3:3: syntax error: invalid literal", 0), 0u) << message;
    EXPECT_EQ(errorOf(""), "x.json:1:1: syntax error: unexpected end of input; expected '[', '{', or a literal");
    EXPECT_EQ(errorOf("{\"format\": \"vkphong-scene/1\",\n}").rfind("x.json:2:1: syntax error: ", 0), 0u);
}

TEST(LoadSceneErrors, nonFiniteNumberIsRefusedWithLineAndColumn) {
    const std::string json = withRoot("{}", "\n\"background\": [1e999, 0, 0],");
    EXPECT_EQ(errorOf(json), "x.json:5:16: number out of range: 1e999");
    EXPECT_EQ(errorOf("[-1e400]"), "x.json:1:2: number out of range: -1e400");
}

TEST(LoadSceneErrors, unreadableFileIsRefusedWithTheSystemsReason) {
    const test::TempDir dir;
    const std::filesystem::path missing = dir.path() / "missing.json";
    EXPECT_EQ(test::loadErrorOf(missing), missing.string() + ": No such file or directory");
    EXPECT_EQ(test::loadErrorOf(dir.path()), dir.path().string() + ": not a regular file (a folder)");
}

TEST(LoadSceneErrors, messagesNameTheFileAsGiven) {
    const test::TempDir dir;
    const auto file = dir.write("robot.json", withRoot(R"({"geometry": [{"mesh": "box", "material": "blue"}]})"));
    try {
        (void)loadScene(file);
        FAIL();
    } catch (const import::SceneError& e) {
        EXPECT_EQ(std::string(e.what()), file.string() + R"(: root.geometry[0].material: unknown material "blue")");
    }
}

TEST(LoadSceneErrors, objPathsResolveRelativeToTheSceneFile) {
    const test::TempDir dir;
    dir.write("sub/meshes/tri.obj", kTriangleObj);
    const std::string json = withRoot(R"({"geometry": [{"mesh": {"obj": "meshes/tri.obj"}, "material": "red"}]})");
    EXPECT_EQ(loadScene(dir.write("sub/a.json", json)).meshes.at(0).indices.size(), 3u);
    const std::string message = errorOf(json);  // "x.json" sits in the working directory: no such OBJ there
    EXPECT_EQ(message.rfind("x.json: root.geometry[0].mesh.obj: meshes/tri.obj: ", 0), 0u) << message;
}

TEST(SetParameter, setsAndClampsToMinAndMax) {
    scene::Scene s = parseScene(withRoot("{}", R"("_": 0,)"), "x.json");
    EXPECT_EQ(setParameter(s, "theta", 45.0f), std::nullopt);
    EXPECT_EQ(s.parameters[1].value, 45.0f);
    EXPECT_EQ(setParameter(s, "theta", 1000.0f), "clamped to max 90");
    EXPECT_EQ(s.parameters[1].value, 90.0f);
    EXPECT_EQ(setParameter(s, "theta", 90.0f), std::nullopt) << "at the bound: nothing clamped";
    EXPECT_EQ(setParameter(s, "theta", -1000.0f), "clamped to min -90");
    EXPECT_EQ(s.parameters[1].value, -90.0f);
    EXPECT_EQ(setParameter(s, "h1", -1e30f), std::nullopt);
    EXPECT_EQ(s.parameters[0].value, -1e30f) << "no bounds, no clamping";
    EXPECT_EQ(s.parameterValues(), (std::vector<float>{-1e30f, -90.0f}));
}

TEST(SetParameter, onAPoseLeavesTheSceneAsLoaded) {
    const scene::Scene s = parseScene(withRoot("{}", R"("_": 0,)"), "x.json");
    scene::Pose pose = scene::filePose(s);
    pose.parameters[0] = 7.0f;
    EXPECT_EQ(setParameter(s, pose, "theta", 1000.0f), "clamped to max 90");
    EXPECT_EQ(pose.parameters, (std::vector<float>{7.0f, 90.0f})) << "only theta changes, clamped";
    EXPECT_EQ(s.parameterValues(), (std::vector<float>{1.0f, 30.0f})) << "the scene keeps the file's values";
}

TEST(SetParameter, clampsWithOnlyOneBound) {
    scene::Scene s = parseScene(replaced(withRoot("{}"), R"("value": 1})", R"("value": 1, "max": 2})"), "x.json");
    EXPECT_EQ(setParameter(s, "h1", 5.0f), "clamped to max 2");
    EXPECT_EQ(s.parameters[0].value, 2.0f);
    EXPECT_EQ(setParameter(s, "h1", -5.0f), std::nullopt);
    EXPECT_EQ(s.parameters[0].value, -5.0f);
}

TEST(SetParameter, unknownParameterIsRefusedListingTheKnownOnes) {
    scene::Scene s = parseScene(withRoot("{}"), "x.json");
    try {
        setParameter(s, "h9", 1.0f);
        FAIL();
    } catch (const AssignmentError& e) {
        EXPECT_EQ(std::string(e.what()), "h9: unknown parameter (parameters: h1, theta)");
    }
    EXPECT_THROW(setParameter(s, "h1", std::nanf("")), AssignmentError);
}

TEST(ParseAssignment, splitsNameAndFiniteValue) {
    EXPECT_EQ(parseAssignment("theta=30"), (std::pair<std::string, float>{"theta", 30.0f}));
    EXPECT_EQ(parseAssignment("h1=-1.5e1"), (std::pair<std::string, float>{"h1", -15.0f}));
    EXPECT_EQ(parseAssignment("x=+0.25"), (std::pair<std::string, float>{"x", 0.25f}));
}

std::string assignmentError(const std::string& text) {
    try {
        (void)parseAssignment(text);
    } catch (const AssignmentError& e) {
        return e.what();
    }
    return "(accepted)";
}

TEST(ParseAssignment, textWithoutANameAndEqualsSignIsRefusedQuotingIt) {
    for (const std::string text : {"theta", "=3", "", "=", "theta3"}) {
        EXPECT_EQ(assignmentError(text), "\"" + text + "\": expected NAME=VALUE");
    }
}

TEST(ParseAssignment, aValueThatIsNotAFiniteFloatSaysSo) {
    for (const std::string text : {"theta=abc", "theta=nan", "theta=inf", "theta=-inf", "theta=1e400", "theta=1e99",
                                   "theta=", "theta=3x", "theta= 3", "theta=+-3", "a=b=1"}) {
        EXPECT_EQ(assignmentError(text), text + ": the value must be a finite number");
    }
}

}  // namespace
}  // namespace vkphong::scenefile
