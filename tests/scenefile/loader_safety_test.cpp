// The loader against inputs that would hang it, exhaust memory or mislead: files that
// are not regular or are too large, keys given twice, paths too long to print, scenes
// over the documented limits (docs/scene_format.md, "Limits"), and the input file list.
#include "import/json_path.h"
#include "scenefile/loader.h"

#include "scene_json.h"
#include "test_util.h"

#include <cstdlib>
#include <pthread.h>
#include <sys/stat.h>

namespace vkphong::scenefile {
namespace {

using test::errorOf;
using test::loadErrorOf;
using test::replaced;
using test::withRoot;

// A scene whose first child draws the OBJ at `path` (as written in the file).
std::string drawingObj(const std::string& path) {
    return withRoot(R"({"children": [{"geometry": [{"mesh": {"obj": ")" + path + R"("}, "material": "red"}]}]})");
}

// Sets VKPHONG_MAX_INPUT_BYTES for one test.
class InputLimit {
public:
    explicit InputLimit(const std::string& bytes) { ::setenv("VKPHONG_MAX_INPUT_BYTES", bytes.c_str(), 1); }
    ~InputLimit() { ::unsetenv("VKPHONG_MAX_INPUT_BYTES"); }
    InputLimit(const InputLimit&) = delete;
    InputLimit& operator=(const InputLimit&) = delete;
};

TEST(LoadSceneInputFiles, objThatIsACharacterDeviceIsRefusedWithItsJsonPathBeforeReading) {
    const test::TempDir dir;
    const auto file = dir.write("scene.json", drawingObj("/dev/zero"));
    EXPECT_EQ(loadErrorOf(file),
              file.string() + ": root.children[0].geometry[0].mesh.obj: /dev/zero: not a regular file (a character device)");
}

TEST(LoadSceneInputFiles, objThatIsAFifoIsRefusedWithoutBlocking) {
    const test::TempDir dir;
    ASSERT_EQ(::mkfifo((dir.path() / "pipe.obj").c_str(), 0600), 0);
    const auto file = dir.write("scene.json", drawingObj("pipe.obj"));
    EXPECT_EQ(loadErrorOf(file), file.string() + ": root.children[0].geometry[0].mesh.obj: " +
                                     (dir.path() / "pipe.obj").string() + ": not a regular file (a FIFO)");
}

TEST(LoadSceneInputFiles, objThatIsAFolderIsRefused) {
    const test::TempDir dir;
    std::filesystem::create_directories(dir.path() / "meshes.obj");
    const auto file = dir.write("scene.json", drawingObj("meshes.obj"));
    EXPECT_EQ(loadErrorOf(file), file.string() + ": root.children[0].geometry[0].mesh.obj: " +
                                     (dir.path() / "meshes.obj").string() + ": not a regular file (a folder)");
}

TEST(LoadSceneInputFiles, objOverTheInputSizeLimitIsRefusedWithItsJsonPath) {
    const test::TempDir dir;
    const auto obj = dir.write("big.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n" + std::string(1000, '#') + "\n");
    const auto file = dir.write("scene.json", drawingObj("big.obj"));
    const InputLimit limit("800");
    EXPECT_EQ(loadErrorOf(file), file.string() + ": root.children[0].geometry[0].mesh.obj: " + obj.string() +
                                     ": 1033 bytes is over the input size limit of 800 bytes "
                                     "(set VKPHONG_MAX_INPUT_BYTES to raise it)");
}

TEST(LoadSceneInputFiles, sceneFileThatIsNotARegularFileIsRefusedBeforeReading) {
    test::expectOnlyRegularFilesRead("pipe.json", loadErrorOf);
}

TEST(LoadSceneInputFiles, sceneFileOverTheInputSizeLimitIsRefused) {
    const test::TempDir dir;
    const std::string json = withRoot("{}");
    const auto file = dir.write("scene.json", json);
    const InputLimit limit(std::to_string(json.size() - 1));
    EXPECT_EQ(loadErrorOf(file), file.string() + ": " + std::to_string(json.size()) +
                                     " bytes is over the input size limit of " + std::to_string(json.size() - 1) +
                                     " bytes (set VKPHONG_MAX_INPUT_BYTES to raise it)");
}

TEST(LoadSceneDuplicateKeys, aKeyGivenTwiceIsRefusedWithItsPathAtAnyDepth) {
    EXPECT_EQ(errorOf(withRoot("{}", R"("background": [0, 0, 0], "background": [1, 1, 1],)")),
              R"(x.json: background: duplicate key "background")");
    EXPECT_EQ(errorOf(withRoot(R"({"children": [{}, {"name": "a", "name": "b"}]})")),
              R"(x.json: root.children[1].name: duplicate key "name")");
    EXPECT_EQ(errorOf(withRoot(R"({"transform": [{"translate": [1, 0, 0], "translate": [0, 1, 0]}]})")),
              R"(x.json: root.transform[0].translate: duplicate key "translate")");
    EXPECT_EQ(errorOf(replaced(withRoot("{}"), R"("red": {"kd": [1, 0, 0]})", R"("red": {"kd": [1, 0, 0]}, "red": {})")),
              R"(x.json: materials.red: duplicate key "red")");
}

TEST(LoadSceneDuplicateKeys, commentsMayRepeatAndWhatTheyHoldIsNotChecked) {
    EXPECT_EQ(errorOf(withRoot(R"({"comment": "a", "comment": "b", "_": 1, "_": {"x": 1, "x": 2}})")), "(accepted)");
}

// `count` nodes each the only child of the one before, the innermost holding `inner`.
std::string nested(std::size_t count, const std::string& inner = "") {
    std::string json = "{" + inner + "}";
    for (std::size_t i = 1; i < count; ++i) json = R"({"children": [)" + json + "]}";
    return json;
}

// The loader's recursion takes under 0.5 KiB of stack a level in a release build (1000
// levels pass with `ulimit -s 512`), so the main thread's 8 MiB are far from the limit.
// AddressSanitizer's redzones make each frame about 16 times larger, so under it the
// deep scene is loaded on a thread with a 64 MiB stack.
std::string errorOfDeep(const std::string& json) {
#if defined(__SANITIZE_ADDRESS__)
    struct Job {
        const std::string& json;
        std::string error;
    } job{json, {}};
    pthread_attr_t attr;
    pthread_attr_init(&attr);
    pthread_attr_setstacksize(&attr, std::size_t(64) << 20);
    pthread_t thread;
    const auto run = [](void* p) -> void* {
        auto* j = static_cast<Job*>(p);
        j->error = errorOf(j->json);
        return nullptr;
    };
    EXPECT_EQ(pthread_create(&thread, &attr, run, &job), 0);
    pthread_join(thread, nullptr);
    pthread_attr_destroy(&attr);
    return job.error;
#else
    return errorOf(json);
#endif
}

TEST(LoadSceneLongPaths, theDepthLimitsMessageKeepsTheFirstThreeAndLastFiveParts) {
    EXPECT_EQ(errorOfDeep(withRoot(nested(1001))),
              "x.json: root.children[0].children[0]...(993 more)..."
              "children[0].children[0].children[0].children[0].children[0]: nodes nested deeper than 1000");
}

TEST(LoadSceneLongPaths, pathsOfTwelvePartsAreWrittenOutWhole) {
    EXPECT_EQ(errorOf(withRoot(nested(11, R"("bogus": 1)"))),
              "x.json: root.children[0].children[0].children[0].children[0].children[0].children[0].children[0]."
              "children[0].children[0].children[0].bogus: unknown field (known: name, transform, geometry, lights, children)");
    EXPECT_EQ(errorOf(withRoot(nested(12, R"("bogus": 1)"))),
              "x.json: root.children[0].children[0]...(5 more)..."
              "children[0].children[0].children[0].children[0].bogus: "
              "unknown field (known: name, transform, geometry, lights, children)");
}

TEST(LoadSceneLimits, jsonNestedDeeperThan2100LevelsIsRefusedWhileParsing) {
    const std::string deep = std::string(3000, '[') + std::string(3000, ']');
    EXPECT_EQ(errorOf(withRoot("{}", R"("_deep": )" + deep + ",")),
              "x.json: _deep[0][0][0]...(2091 more)...[0][0][0][0][0]: JSON nested deeper than 2100 levels");
}

// A root with `children` empty children: 1 + children nodes.
std::string wideRoot(std::size_t children) {
    std::string list;
    for (std::size_t i = 0; i < children; ++i) list += i ? ",{}" : "{}";
    return withRoot(R"({"children": [)" + list + "]}");
}

TEST(LoadSceneLimits, atMost100000Nodes) {
    EXPECT_EQ(errorOf(wideRoot(99'999)), "(accepted)");
    EXPECT_EQ(errorOf(wideRoot(100'000)), "x.json: root.children[99999]: at most 100000 nodes are supported");
}

TEST(LoadSceneLimits, atMost100000GeometryItems) {
    const auto drawing = [](std::size_t items) {
        std::string list;
        for (std::size_t i = 0; i < items; ++i) list += std::string(i ? "," : "") + R"({"mesh": "box", "material": "red"})";
        return withRoot(R"({"geometry": [)" + list + "]}");
    };
    EXPECT_EQ(errorOf(drawing(100'000)), "(accepted)");
    EXPECT_EQ(errorOf(drawing(100'001)), "x.json: root.geometry[100000]: at most 100000 geometry items are supported");
}

TEST(LoadSceneLimits, theDefaultsAreTheDocumentedOnes) {
    const scene::Limits defaults;
    EXPECT_EQ(scene::kMaxNodeDepth, 1000);
    EXPECT_EQ(defaults.nodes, 100'000u);
    EXPECT_EQ(defaults.geometry, 100'000u);
    EXPECT_EQ(defaults.meshTriangles, 4'000'000u);
    EXPECT_EQ(defaults.sceneTriangles, 8'000'000u);
}

TEST(LoadSceneLimits, trianglesPerObjAreLimitedAndTheMessageNamesTheFile) {
    const test::TempDir dir;
    const auto obj = dir.write("hexagon.obj", "v 1 0 0\nv 1 1 0\nv 0 2 0\nv -1 1 0\nv -1 0 0\nv 0 -1 0\nf 1 2 3 4 5 6\n");
    const auto file = dir.write("scene.json", drawingObj("hexagon.obj"));
    EXPECT_EQ(loadScene(file, scene::Limits{.meshTriangles = 4}).meshes.at(0).indices.size(), 12u);
    try {
        (void)loadScene(file, scene::Limits{.meshTriangles = 3});
        FAIL() << "accepted 4 triangles over a limit of 3";
    } catch (const import::SceneError& e) {
        EXPECT_EQ(std::string(e.what()), file.string() + ": root.children[0].geometry[0].mesh.obj: " + obj.string() +
                                             ": at most 3 triangles per mesh are supported, got 4");
    }
}

TEST(LoadSceneLimits, trianglesInAllMeshesAreLimitedCountingEachMeshOnce) {
    const test::TempDir dir;
    dir.write("a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    dir.write("b.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const auto file = dir.write("scene.json", withRoot(R"({"geometry": [{"mesh": "box", "material": "red"},
        {"mesh": {"obj": "a.obj"}, "material": "red"}, {"mesh": "box", "material": "red"},
        {"mesh": {"obj": "b.obj"}, "material": "red"}]})"));
    EXPECT_EQ(loadScene(file, scene::Limits{.sceneTriangles = 14}).meshes.size(), 3u);  // 12 + 1 + 1
    try {
        (void)loadScene(file, scene::Limits{.sceneTriangles = 13});
        FAIL() << "accepted 14 triangles over a limit of 13";
    } catch (const import::SceneError& e) {
        EXPECT_EQ(std::string(e.what()),
                  file.string() + ": root.geometry[3].mesh: at most 13 triangles in all meshes are supported, got 14 with this one");
    }
}

TEST(SceneInputFiles, areTheSceneFileThenEachObjOnceInFirstUseOrder) {
    const test::TempDir dir;
    dir.write("meshes/b.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    dir.write("a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const std::string json = withRoot(R"({"geometry": [{"mesh": {"obj": "meshes/b.obj"}, "material": "red"},
        {"mesh": "box", "material": "red"}],
        "children": [{"geometry": [{"mesh": {"obj": "a.obj"}, "material": "red"},
                                   {"mesh": {"obj": "meshes/b.obj"}, "material": "red"}]}]})");
    const auto file = dir.write("scene.json", json);
    EXPECT_EQ(loadScene(file).inputFiles,
              (std::vector<std::filesystem::path>{file, dir.path() / "meshes/b.obj", dir.path() / "a.obj"}));
    EXPECT_EQ(parseScene(json, dir.path() / "text.json").inputFiles,
              (std::vector<std::filesystem::path>{dir.path() / "meshes/b.obj", dir.path() / "a.obj"}))
        << "text read from no file: only the OBJs";
    EXPECT_EQ(parseScene(withRoot("{}"), "x.json").inputFiles, std::vector<std::filesystem::path>{});
}

TEST(SceneNodes, rememberTheirJsonPathAndTheSceneItsFile) {
    NodePaths paths;
    const scene::Scene s = parseScene(withRoot(R"({"children": [{}, {"children": [{}]}]})"), "dir/x.json", {}, &paths);
    EXPECT_EQ(s.file, std::filesystem::path("dir/x.json"));
    EXPECT_EQ(paths.of({}).text(), "root");
    EXPECT_EQ(paths.of({1}).text(), "root.children[1]");
    EXPECT_EQ(paths.of({1, 0}).text(), "root.children[1].children[0]");
}

TEST(JsonPathText, joinsKeysWithDotsAndKeepsLeadingIndicesAsParts) {
    EXPECT_EQ(import::JsonPath().text(), "");
    EXPECT_EQ(import::JsonPath().index(2).key("a").index(0).index(1).key("b").text(), "[2].a[0][1].b");
    import::JsonPath deep = import::JsonPath().index(0);
    for (int i = 0; i < 12; ++i) deep = deep.index(0);  // 13 parts
    EXPECT_EQ(deep.text(), "[0][0][0]...(5 more)...[0][0][0][0][0]");
}

}  // namespace
}  // namespace vkphong::scenefile
