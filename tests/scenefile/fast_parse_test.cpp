// The loader's two parses (two_parses.h): simdjson's, tried first, gives the Scene that
// nlohmann's gives, field by field, for every scene the project ships and every model
// imported into one; whatever it refuses is read by nlohmann's, so every message is the
// one the loader always wrote.
#include "fast_document.h"
#include "two_parses.h"

#include "import/json_parse.h"
#include "scenefile/loader.h"

#include "scene_json.h"
#include "scene_text.h"
#include "test_util.h"

#include <fstream>
#include <sstream>

namespace vkphong::scenefile {
namespace {

std::string fileText(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// The fast parse accepts `json` and gives what the checked one gives.
void expectSameScene(const std::string& json, const std::filesystem::path& origin) {
    NodePaths fastPaths, checkedPaths;
    const std::optional<scene::Scene> fast = parseSceneFast(json, origin, {}, &fastPaths);
    ASSERT_TRUE(fast.has_value()) << origin << ": the fast parse refused it";
    const scene::Scene checked = parseSceneChecked(json, origin, {}, &checkedPaths);
    EXPECT_EQ(test::sceneText(*fast, fastPaths), test::sceneText(checked, checkedPaths)) << origin;
}

// The message of the checked parse, or "(accepted)".
std::string checkedError(const std::string& json) {
    try {
        (void)parseSceneChecked(json, "x.json", {}, nullptr);
    } catch (const import::SceneError& e) {
        return e.what();
    }
    return "(accepted)";
}

// The fast parse refuses `json`, and parseScene gives the checked parse's message.
void expectFallback(const std::string& json, const std::string& message) {
    EXPECT_FALSE(parseSceneFast(json, "x.json", {}, nullptr).has_value()) << json.substr(0, 200);
    EXPECT_EQ(checkedError(json), message);
    EXPECT_EQ(test::errorOf(json), message);
}

std::vector<std::filesystem::path> filesIn(const std::filesystem::path& folder, const std::vector<std::string>& extensions) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        const std::string ext = entry.path().extension().string();
        if (std::find(extensions.begin(), extensions.end(), ext) != extensions.end()) files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

TEST(FastParse, givesTheSceneOfEveryShippedSceneFile) {
    const std::filesystem::path root = std::filesystem::path(VKPHONG_ASSETS_DIR).parent_path();
    std::vector<std::filesystem::path> scenes = filesIn(root / "assets" / "scenes", {".json"});
    scenes.push_back(root / "tests" / "glref" / "inspect_boxes.json");
    scenes.push_back(root / "bench" / "empty.json");
    ASSERT_GE(scenes.size(), 9u);
    for (const auto& file : scenes) expectSameScene(fileText(file), file);
}

// Each model of tests/data imported twice (the second import names its nodes anew):
// the models' nodes, meshes, materials, textures, animations and cameras, and their
// warnings. A model the importer refuses is refused with the same message.
TEST(FastParse, givesTheSceneOfEveryTestModelImported) {
    const std::filesystem::path data(VKPHONG_TEST_DATA_DIR);
    std::vector<std::filesystem::path> models = filesIn(data / "gltf", {".gltf", ".glb", ".obj"});
    for (const auto& obj : filesIn(data / "obj", {".obj"})) models.push_back(obj);
    ASSERT_GE(models.size(), 30u);
    std::size_t read = 0;
    for (const auto& model : models) {
        const std::string json = test::withRoot(R"({"children": [{"import": ")" + model.string() + R"("},
            {"name": "again", "import": ")" + model.string() + R"("}]})");
        const std::string refused = checkedError(json);
        if (refused != "(accepted)") {
            EXPECT_EQ(test::errorOf(json), refused);
            continue;
        }
        expectSameScene(json, "x.json");
        ++read;
    }
    EXPECT_GE(read, 25u);
}

// What the loader tests' full scene holds, and what a parser could read differently:
// escapes, -0, numbers at the edge of a float, integers past 2^53 and 2^63, comments that hold
// anything (a key twice in a comment's object is allowed), obj meshes, every light,
// an animation and a fitted camera.
TEST(FastParse, givesTheSceneOfEveryFeature) {
    const test::TempDir dir;
    dir.write("meshes/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const std::string json = R"({ "format": "vkphong-scene/1", "color": "srgb",
      "_note": {"a": 1, "a": [2, {"b": 3, "b": 4}], "large": 18446744073709551615},
      "camera": { "fit": true, "direction": [1, 2, 3e0], "fovy": 40.5 },
      "background": [0.1, 2E-1, 0.30000001192092896],
      "lighting": { "ambient": [0, -0, 0.0],
        "lights": [ { "type": "directional", "to_light": [1, 2, 2], "intensity": [9007199254740993, 1e-400, 3.4028234663852886e38] },
                    { "type": "point", "position": [1, 2, 3], "attenuation": [1, 0.5, 0.25] },
                    { "type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "cutoff": 30, "exponent": 8 } ] },
      "parameters": { "th\u00e9ta": { "value": 30, "min": -180, "max": 180 }, "h": { "value": 1.5 },
                      "comment": "not a parameter", "_x": {"value": "anything"} },
      "materials": { "r\"ed": { "ke": [0.1, 0, 0], "ks": [1, 0.9, 0.8], "shininess": 32 }, "blank": {} },
      "animation": { "loop": true, "duration": 4,
                     "tracks": { "h": { "interpolation": "cubic", "keys": [[0, 1], [1, 2], [2.5, 0.5]] } } },
      "root": { "name": "base\ttab\u00e9\ud83d\ude00", "comment": "a comment key",
        "transform": [ { "rotate": { "angle": "th\u00e9ta", "axis": [0, 1, 0] } }, { "_why": "comment", "scale": [1, "-h", 1] } ],
        "geometry": [ { "mesh": { "obj": "meshes/tri.obj" }, "material": "r\"ed" },
                      { "mesh": "sphere", "material": "blank", "transform": [ { "translate": [-0.0, 1e-45, -0] } ] } ],
        "lights": [ { "type": "point", "position": [0, 1, 0], "intensity": [0.5, 0.5, 0.5] } ],
        "children": [ { "name": "m", "transform": [ { "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 4, "h", 6, 1] } ],
                        "geometry": [ { "mesh": "cylinder", "material": "blank" }, { "mesh": "plane", "material": "r\"ed" } ] },
                      { "children": [ { "children": [ { "geometry": [ { "mesh": "box", "material": "blank" } ] } ] } ] } ] } })";
    expectSameScene(json, dir.path() / "scene.json");
}

// A chain at the depth limit, and the flat 10,000-node grid of the benchmark.
TEST(FastParse, givesTheSceneOfTheDeepestAndTheWidestTrees) {
    std::string chain = R"({"name": "n", "geometry": [{"mesh": "box", "material": "red"}], "transform": [{"translate": [1, 0, 0]}])";
    std::string deep = chain + "}";
    for (int i = 1; i < scene::kMaxNodeDepth; ++i) deep = chain + R"(, "children": [)" + deep + "]}";
    expectSameScene(test::withRoot(deep), "x.json");
    std::string grid = R"({"children": [)";
    for (int i = 0; i < 10000; ++i) {
        grid += (i ? "," : "") + (R"({"name": "b)" + std::to_string(i) + R"(", "transform": [{"translate": [)") +
                std::to_string(i % 100 * 1.5) + ", 0, " + std::to_string(i / 100 * 1.5) +
                R"(]}], "geometry": [{"mesh": "box", "material": "red"}]})";
    }
    expectSameScene(test::withRoot(grid + "]}"), "x.json");
}

// What the fast parse cannot tell apart from "0" (an animation index of -0, which
// nlohmann reads as a signed integer), and what simdjson refuses that nlohmann reads
// (a byte-order mark, a NUL after the document, an integer past 64 bits): read by
// nlohmann, as before.
TEST(FastParse, fallsBackWhereSimdjsonReadsOtherwise) {
    const std::string model = std::string(VKPHONG_TEST_DATA_DIR) + "/gltf/animated.gltf";
    const std::string minusZero = test::withRoot(R"({"children": [{"import": ")" + model + R"(", "animation": -0}]})");
    EXPECT_FALSE(parseSceneFast(minusZero, "x.json", {}, nullptr).has_value());
    EXPECT_EQ(test::errorOf(minusZero), checkedError(minusZero));
    const std::string zero = test::withRoot(R"({"children": [{"import": ")" + model + R"(", "animation": 0}]})");
    EXPECT_FALSE(parseSceneFast(zero, "x.json", {}, nullptr).has_value());
    EXPECT_EQ(test::errorOf(zero), "(accepted)");
    for (const std::string& odd : {"\xef\xbb\xbf" + test::withRoot("{}"), test::withRoot("{}") + std::string(1, '\0'),
                                   test::withRoot(R"({"_big": 123456789012345678901234567890})")}) {
        EXPECT_FALSE(parseSceneFast(odd, "x.json", {}, nullptr).has_value());
        EXPECT_EQ(test::errorOf(odd), "(accepted)");
    }
}

// The fast document refuses what parseJson refuses: nesting past kMaxJsonDepth (even
// inside a comment) and a key given twice outside comments; it takes the deepest
// nesting parseJson takes.
TEST(FastParse, refusesWhatTheCheckedParseRefuses) {
    const auto nested = [](std::size_t depth) {
        return R"({"_deep": )" + std::string(depth - 1, '[') + std::string(depth - 1, ']') + "}";
    };
    EXPECT_TRUE(FastDocument(nested(import::kMaxJsonDepth)).root().has_value());
    EXPECT_NO_THROW(import::parseJson(nested(import::kMaxJsonDepth), "x.json"));
    EXPECT_FALSE(FastDocument(nested(import::kMaxJsonDepth + 1)).root().has_value());
    EXPECT_THROW(import::parseJson(nested(import::kMaxJsonDepth + 1), "x.json"), import::SceneError);
    EXPECT_TRUE(FastDocument(R"({"_c": {"a": 1, "a": 2}, "comment": 1, "comment": 2, "_c": 3})").root().has_value());
    EXPECT_FALSE(FastDocument(R"({"a": {"b": 1, "c": 2, "b": 3}})").root().has_value());
    std::string many = R"({"k0": 0)";  // past the pairwise comparison: sorted
    for (int i = 1; i < 40; ++i) many += R"(, "k)" + std::to_string(i) + R"(": 0)";
    EXPECT_TRUE(FastDocument(many + "}").root().has_value());
    EXPECT_FALSE(FastDocument(many + R"(, "k17": 1})").root().has_value());
}

// Refused files give the messages they always gave (loader_test.cpp checks many more).
TEST(FastParse, refusedFilesKeepTheirMessages) {
    expectFallback(test::withRoot(R"({"children": [{"geometry": [], "geometry": []}]})"),
                   R"(x.json: root.children[0].geometry: duplicate key "geometry")");
    expectFallback(test::withRoot(R"({"children": [{"nmae": "typo"}]})"),
                   "x.json: root.children[0].nmae: unknown field (known: name, transform, geometry, lights, children)");
    expectFallback(test::withRoot(R"({"transform": [{"translate": [1, 2, 1e39]}]})"),
                   "x.json: root.transform[0].translate[2]: number 1e+39 is too large for a float");
    expectFallback(test::withRoot(R"({"transform": [{"translate": [1, 2, 1e999]}]})"),
                   "x.json:4:91: number out of range: 1e999");
    expectFallback(test::withRoot(R"({"name": "a)" + std::string(1, '\x01') + R"("})"),
                   checkedError(test::withRoot(R"({"name": "a)" + std::string(1, '\x01') + R"("})")));
    expectFallback(test::withRoot(R"({"geometry": [{"mesh": "box", "material": "red"}]} x)"),
                   checkedError(test::withRoot(R"({"geometry": [{"mesh": "box", "material": "red"}]} x)")));
}

}  // namespace
}  // namespace vkphong::scenefile
