// What vkphong says of the broken and old glTF files of Debian's assimp-testmodels (issue
// 20, problem 9): glTF 1.0 named as such, and every refusal in vkphong's words with the
// file and a JSON path, never tinygltf's text.
#include "gltf/gltf_reader_error.h"
#include "scenefile/model_scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace vkphong::import {
namespace {

const std::filesystem::path kCorpus = "/usr/share/assimp/models";

// The message sceneForModel refuses the corpus file `name` with, or "(accepted)".
std::string refusalOf(const std::string& name) {
    try {
        (void)scenefile::sceneForModel(kCorpus / name);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "(accepted)";
}

#define SKIP_WITHOUT_CORPUS()                                                                                           \
    if (!std::filesystem::exists(kCorpus / "glTF2")) GTEST_SKIP() << kCorpus << " is absent (Debian's assimp-testmodels)"

TEST(GltfCorpusMessages, glTF1IsNamedWhetherItsVersionIsANumberOrAString) {
    SKIP_WITHOUT_CORPUS();
    EXPECT_EQ(refusalOf("glTF/CesiumMilkTruck/CesiumMilkTruck.gltf"),
              (kCorpus / "glTF/CesiumMilkTruck/CesiumMilkTruck.gltf").string() +
                  ": glTF 1.0 is not supported (asset.version 1); vkphong reads glTF 2.0");
    EXPECT_EQ(refusalOf("glTF/TwoBoxes/TwoBoxes.gltf"),
              (kCorpus / "glTF/TwoBoxes/TwoBoxes.gltf").string() +
                  ": glTF 1.0 is not supported (asset.version \"1.0\"); vkphong reads glTF 2.0");
    EXPECT_EQ(refusalOf("glTF/BoxTextured-glTF-Binary/BoxTextured.glb"),
              (kCorpus / "glTF/BoxTextured-glTF-Binary/BoxTextured.glb").string() +
                  ": glTF 1.0 is not supported (GLB version 1); vkphong reads glTF 2.0");
}

TEST(GltfCorpusMessages, theWrongTypesFilesAreRefusedAtTheirJsonPathOrRead) {
    SKIP_WITHOUT_CORPUS();
    const struct {
        const char* file;
        const char* message;  // after "FILE: "
    } cases[] = {
        {"glTF2/wrongTypes/badArray.gltf", "meshes[0].primitives: expected a non-empty array, got an object"},
        {"glTF2/wrongTypes/badObject.gltf", "materials[0].pbrMetallicRoughness: expected an object, got an array"},
        {"glTF2/SchemaFailures/sceneWrongType.gltf", "scene: expected a non-negative integer, got a string"},
    };
    for (const auto& c : cases) EXPECT_EQ(refusalOf(c.file), (kCorpus / c.file).string() + ": " + c.message);
    // A scene's name of the wrong type is not read; a KHR_texture_transform that is not
    // an object is warned about and ignored.
    EXPECT_EQ(refusalOf("glTF2/wrongTypes/badString.gltf"), "(accepted)");
    // A texture reference naming no texture is left off with a warning (as f3d draws it).
    EXPECT_EQ(refusalOf("glTF2/wrongTypes/badNumber.gltf"), "(accepted)");
    EXPECT_EQ(refusalOf("glTF2/wrongTypes/badUint.gltf"), "(accepted)");
    const scene::Scene s = scenefile::sceneForModel(kCorpus / "glTF2/wrongTypes/badExtension.gltf");
    EXPECT_EQ(s.loadWarnings, std::vector<std::string>{(kCorpus / "glTF2/wrongTypes/badExtension.gltf").string() +
                                                       ": materials[0].pbrMetallicRoughness.baseColorTexture.extensions."
                                                       "KHR_texture_transform: expected an object, got a string: ignored"});
}

// Every .gltf and .glb of the corpus is read or refused in vkphong's words: no message of
// tinygltf's ("'index' property is missing in NormalTextureInfo.") gets through.
TEST(GltfCorpusMessages, noRefusalOfTheCorpusQuotesTinygltf) {
    SKIP_WITHOUT_CORPUS();
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(kCorpus)) {
        const std::string ext = entry.path().extension().string();
        if (ext != ".gltf" && ext != ".glb") continue;
        ++files;
        const std::string message = refusalOf(std::filesystem::relative(entry.path(), kCorpus).string());
        if (message == "(accepted)") continue;
        EXPECT_TRUE(message.starts_with(entry.path().string() + ": ")) << message;
        for (const char* raw : {"tinygltf", "property is missing in", "not valid glTF 2.0 ("}) {
            EXPECT_EQ(message.find(raw), std::string::npos) << message;
        }
    }
    EXPECT_GT(files, 40u);
}

}  // namespace
}  // namespace vkphong::import

namespace vkphong::import {
namespace {

// The net below the own check: tinygltf's messages in vkphong's form, at the first JSON
// path that shows the problem.
TEST(GltfReaderErrors, tinygltfsMessagesGetAJsonPathAndVkphongsWords) {
    const Json doc = Json::parse(R"({"samplers": [{"name": "a"}, {"name": 5}], "bufferViews": [{"buffer": 0}, {"byteLength": 4}],
                                     "buffers": [{"byteLength": 4}]})");
    EXPECT_EQ(readerError("'name' property is not a string type.\n", doc, "m.gltf"), "m.gltf: samplers[1].name: expected a string");
    EXPECT_EQ(readerError("'byteLength' property is missing in BufferView.\n", doc, "m.gltf"),
              "m.gltf: bufferViews[0]: missing property \"byteLength\"");
    EXPECT_EQ(readerError("'uri' is missing from non binary glTF file buffer.\n", doc, "m.gltf"),
              "m.gltf: buffers[0]: missing property \"uri\" (only a GLB's buffer 0 may have none)");
    EXPECT_EQ(readerError("Invalid image data for image[3] name = \"x\"\n", doc, "m.gltf"),
              "m.gltf: images[3]: the image could not be read");
    EXPECT_EQ(readerError("'joints' property is missing in Widget.\n", doc, "m.gltf"),
              "m.gltf: missing property \"joints\" in a Widget");
    EXPECT_EQ(readerError("something new\n", doc, "m.gltf"), "m.gltf: not valid glTF 2.0 (something new)");
}

}  // namespace
}  // namespace vkphong::import
