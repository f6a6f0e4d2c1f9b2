// Every class of glTF file vkphong refuses, each with its message: the file, then the
// glTF JSON path or accessor, then what is wrong; inside a scene, after the scene file and
// the import's JSON path. Each case is a small valid file with one thing broken.
#include "scenefile/loader.h"
#include "scenefile/model_scene.h"

#include "gltf_data.h"
#include "scene_json.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstring>

namespace vkphong::import {
namespace {

using nlohmann::json;

std::string base64(const std::string& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        std::uint32_t n = std::uint32_t(static_cast<unsigned char>(bytes[i])) << 16;
        if (i + 1 < bytes.size()) n |= std::uint32_t(static_cast<unsigned char>(bytes[i + 1])) << 8;
        if (i + 2 < bytes.size()) n |= std::uint32_t(static_cast<unsigned char>(bytes[i + 2]));
        out += digits[(n >> 18) & 63];
        out += digits[(n >> 12) & 63];
        out += i + 1 < bytes.size() ? digits[(n >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? digits[n & 63] : '=';
    }
    return out;
}

std::string bytesOf(const std::vector<float>& floats, const std::vector<std::uint16_t>& shorts) {
    std::string out(floats.size() * 4 + shorts.size() * 2, '\0');
    std::memcpy(out.data(), floats.data(), floats.size() * 4);
    if (!shorts.empty()) std::memcpy(out.data() + floats.size() * 4, shorts.data(), shorts.size() * 2);
    return out;
}

// One triangle: 36 bytes of positions, then 3 unsigned short indices.
json triangle(const std::vector<float>& positions = {0, 0, 0, 1, 0, 0, 0, 1, 0},
              const std::vector<std::uint16_t>& indices = {0, 1, 2}) {
    const std::string bytes = bytesOf(positions, indices);
    return json::parse(R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "tri", "mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
        "materials": [{"name": "m"}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                      {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                        {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
        "buffers": [{"byteLength": 42, "uri": "data:application/octet-stream;base64,)" + base64(bytes) + R"("}]})");
}

class GltfRefusals : public ::testing::Test {
protected:
    // The message sceneForModel gives for `doc` written as model.gltf ("(accepted)" if none).
    std::string errorOf(const json& doc) const { return errorOfText(doc.dump()); }
    std::string errorOfText(const std::string& text, const std::string& name = "model.gltf") const {
        const auto file = dir_.write(name, text);
        try {
            (void)scenefile::sceneForModel(file);
        } catch (const SceneError& e) {
            return e.what();
        }
        return "(accepted)";
    }
    // The scene `doc` written as model.gltf makes (for its warnings).
    scene::Scene sceneOf(const json& doc) const { return scenefile::sceneForModel(dir_.write("model.gltf", doc.dump())); }
    // `doc` with image wood.png as its material's base colour.
    static json textured(json doc) {
        doc["images"] = json::parse(R"([{"uri": "wood.png"}])");
        doc["textures"] = json::parse(R"([{"source": 0}])");
        doc["materials"][0]["pbrMetallicRoughness"] = json::parse(R"({"baseColorTexture": {"index": 0}})");
        return doc;
    }
    // What every message starts with.
    std::string file() const { return (dir_.path() / "model.gltf").string() + ": "; }

    test::TempDir dir_;
};

TEST_F(GltfRefusals, theBaseFileIsAccepted) { EXPECT_EQ(errorOf(triangle()), "(accepted)"); }

TEST_F(GltfRefusals, requiredExtensionsVkphongLacksAreNamed) {
    json doc = triangle();
    doc["extensionsRequired"] = {"KHR_mesh_quantization", "KHR_draco_mesh_compression"};
    EXPECT_EQ(errorOf(doc), file() + "extensionsRequired[1]: the file requires extension KHR_draco_mesh_compression, "
                                     "which vkphong does not support (decompress it first, e.g. with gltfpack or "
                                     "gltf-transform)");
    doc["extensionsRequired"] = {"EXT_meshopt_compression"};
    EXPECT_EQ(errorOf(doc), file() + "extensionsRequired[0]: the file requires extension EXT_meshopt_compression, "
                                     "which vkphong does not support (decompress it first, e.g. with gltfpack or "
                                     "gltf-transform)");
    doc["extensionsRequired"] = {"KHR_materials_emissive_strength"};
    doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};  // used but not required: readable without
    EXPECT_EQ(errorOf(doc), "(accepted)");
}

TEST_F(GltfRefusals, glTF1AndOtherVersionsAreRefused) {
    json doc = triangle();
    doc["asset"]["version"] = "1.0";
    EXPECT_EQ(errorOf(doc), file() + "glTF 1.0 is not supported (asset.version \"1.0\"); vkphong reads glTF 2.0");
    doc["asset"]["version"] = 1.0;
    EXPECT_EQ(errorOf(doc), file() + "glTF 1.0 is not supported (asset.version 1.0); vkphong reads glTF 2.0");
    doc["asset"]["version"] = "3.0";
    EXPECT_EQ(errorOf(doc), file() + "asset.version: unsupported glTF version \"3.0\" (vkphong reads glTF 2.0)");
    doc.erase("asset");
    EXPECT_EQ(errorOf(doc), file() + "missing property \"asset\"");
    doc["meshes"] = json::parse(R"({"box": {"primitives": []}})");  // 1.0's objects by id
    EXPECT_EQ(errorOf(doc), file() + "glTF 1.0 is not supported (its meshes, nodes or accessors are objects by id); "
                                     "vkphong reads glTF 2.0");
}

TEST_F(GltfRefusals, wrongJsonTypesAreRefusedWithTheirPath) {
    json doc = triangle();
    doc["nodes"][0]["mesh"] = "0";
    EXPECT_EQ(errorOf(doc), file() + "nodes[0].mesh: expected a non-negative integer, got a string");
    doc = triangle();
    doc["nodes"][0]["name"] = 5;
    EXPECT_EQ(errorOf(doc), file() + "nodes[0].name: expected a string, got a number");
    doc = triangle();
    doc["materials"][0]["doubleSided"] = "yes";
    EXPECT_EQ(errorOf(doc), file() + "materials[0].doubleSided: expected a boolean, got a string");
    doc = triangle();
    doc["nodes"][0]["translation"] = {1, 2};
    EXPECT_EQ(errorOf(doc), file() + "nodes[0].translation: expected an array of 3 numbers, got an array");
    doc = triangle();
    doc["accessors"][0]["count"] = 1.5;
    EXPECT_EQ(errorOf(doc), file() + "accessors[0].count: expected a non-negative integer, got 1.5");
    doc = triangle();
    doc["materials"][0]["pbrMetallicRoughness"] = {{"metallicFactor", 2}};
    EXPECT_EQ(errorOf(doc), file() + "materials[0].pbrMetallicRoughness.metallicFactor: 2 is outside [0, 1]");
    EXPECT_EQ(errorOfText("{\"asset\": "), file().substr(0, file().size() - 2) + ":1:11: syntax error: unexpected end of input; expected '[', '{', or a literal");
}

// IndexOutOfRange.gltf of assimp's corpus: f3d and assimp draw the triangles left.
TEST_F(GltfRefusals, aTriangleIndexingPastTheVerticesIsDroppedWithAWarningWhileOthersRemain) {
    json doc = triangle({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2, 0, 1, 5});
    doc["accessors"][1]["count"] = 6;
    doc["bufferViews"][1]["byteLength"] = 12;
    doc["buffers"][0]["byteLength"] = 48;
    const scene::Scene s = sceneOf(doc);
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].indices.size(), 3u);
    ASSERT_EQ(s.loadWarnings.size(), 1u);
    EXPECT_EQ(s.loadWarnings[0], (dir_.path() / "model.gltf").string() + ": 1 triangle indexes past their primitive's vertices: dropped");
}

// wrongTypes/badNumber.gltf and badUint.gltf of assimp's corpus: a texture reference
// naming no texture leaves that map off, as f3d and assimp draw such a file.
TEST_F(GltfRefusals, aTextureReferenceWithoutAValidIndexIsLeftOffWithAWarning) {
    json doc = triangle();
    doc["materials"][0]["normalTexture"] = json::parse(R"({"scale": 1})");
    doc["materials"][0]["pbrMetallicRoughness"] = json::parse(R"({"baseColorTexture": {"index": -1}})");
    const scene::Scene s = sceneOf(doc);
    ASSERT_EQ(s.meshes.size(), 1u);  // the data: URI buffer still read after the document is rewritten
    EXPECT_EQ(s.meshes[0].indices.size(), 3u);
    EXPECT_FALSE(s.materials.at(0).normalMap);
    EXPECT_FALSE(s.materials.at(0).texture);
    const std::string f = (dir_.path() / "model.gltf").string();
    EXPECT_EQ(s.loadWarnings, (std::vector<std::string>{
                                  f + ": materials[0].normalTexture: missing property \"index\": ignored (drawn without this map)",
                                  f + ": materials[0].pbrMetallicRoughness.baseColorTexture: index: expected a non-negative "
                                      "integer, got -1: ignored (drawn without this map)"}));
}

TEST_F(GltfRefusals, indicesOutOfRangeAreRefused) {
    json doc = triangle();
    doc["nodes"][0]["mesh"] = 3;
    EXPECT_EQ(errorOf(doc), file() + "nodes[0].mesh: index 3 out of range (1 meshes)");
    doc = triangle();
    doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 9;
    EXPECT_EQ(errorOf(doc), file() + "meshes[0].primitives[0].attributes.NORMAL: index 9 out of range (2 accessors)");
    EXPECT_EQ(errorOf(triangle({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 3})),
              file() + "meshes[0].primitives[0].indices: accessors[1]: element 2: index out of range (3 vertices)");
}

TEST_F(GltfRefusals, anAccessorOrBufferViewPastItsBufferIsRefused) {
    json doc = triangle();
    doc["accessors"][0]["count"] = 4;
    EXPECT_EQ(errorOf(doc), file() + "meshes[0].primitives[0].attributes.POSITION: accessors[0]: 4 elements from byte 0, "
                                     "12 apart, run past the end of bufferViews[0] (36 bytes)");
    doc = triangle();
    doc["bufferViews"][1]["byteLength"] = 8;
    EXPECT_EQ(errorOf(doc), file() + "meshes[0].primitives[0].indices: accessors[1]: bufferViews[1]: bytes 36..44 run past "
                                     "the end of buffers[0] (42 bytes)");
    doc = triangle();
    doc["accessors"][0]["sparse"] = json::parse(R"({"count": 1, "indices": {"bufferView": 1, "componentType": 5123},
                                                    "values": {"bufferView": 1}})");
    EXPECT_EQ(errorOf(doc), file() + "meshes[0].primitives[0].attributes.POSITION: accessors[0].sparse: values: 1 values run "
                                     "past the end of their buffer view");
}

TEST_F(GltfRefusals, aMissingBufferIsRefusedNamingItsUri) {
    json doc = triangle();
    doc["buffers"][0]["uri"] = "missing%20file.bin";
    EXPECT_EQ(errorOf(doc), file() + "buffers[0].uri: " + (dir_.path() / "missing file.bin").string() +
                                     ": No such file or directory");
    dir_.write("short.bin", std::string(10, '\0'));
    doc = triangle();
    doc["buffers"][0]["uri"] = "short.bin";
    EXPECT_EQ(errorOf(doc), file() + "buffers[0].uri: " + (dir_.path() / "short.bin").string() +
                                     ": 10 bytes, but the buffer's byteLength is 42");
}

TEST_F(GltfRefusals, externalBuffersAndImagesAreReadAndListedAsInputFiles) {
    json doc = triangle();
    const std::string bytes = bytesOf({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2});
    dir_.write("tri angle.bin", bytes + std::string(2, '\0'));  // padded beyond byteLength: allowed
    dir_.write("wood.png", "not decoded");
    doc["buffers"][0]["uri"] = "tri%20angle.bin";
    doc["images"] = json::parse(R"([{"uri": "wood.png"}])");
    const auto file = dir_.write("model.gltf", doc.dump());
    EXPECT_EQ(scenefile::sceneForModel(file).inputFiles,
              (std::vector<std::filesystem::path>{file, dir_.path() / "tri angle.bin", dir_.path() / "wood.png"}));
}

// Issue 20, problem 3: a missing or undecodable image is one warning, and the maps
// using it are left off; the model draws as without them.
TEST_F(GltfRefusals, aMissingImageIsOneWarningAndItsMapsAreLeftOff) {
    json doc = textured(triangle());
    doc["materials"][0]["emissiveTexture"] = json::parse(R"({"index": 0})");
    const scene::Scene s = sceneOf(doc);
    EXPECT_EQ(s.loadWarnings, std::vector<std::string>{file() + "images[0].uri: " + (dir_.path() / "wood.png").string() +
                                                       ": No such file or directory: the map is left off (drawn as "
                                                       "without it)"});
    EXPECT_TRUE(s.textures.empty());
    EXPECT_FALSE(s.materials.at(0).texture);
    EXPECT_FALSE(s.materials.at(0).emissiveMap);
    doc["images"][0]["uri"] = "https://example.com/wood.png";  // not fetched: as missing
    EXPECT_EQ(sceneOf(doc).loadWarnings,
              std::vector<std::string>{file() + "images[0].uri: remote URIs are not fetched (\"https://example.com/wood.png\"): "
                                                "the map is left off (drawn as without it)"});
    doc["images"][0]["uri"] = "folder";  // not a regular file: refused, as every such input
    std::filesystem::create_directory(dir_.path() / "folder");
    EXPECT_EQ(errorOf(doc).find(file() + "images[0].uri: "), 0u) << errorOf(doc);
}

TEST_F(GltfRefusals, anImageThatCannotBeDecodedIsOneWarningNamingItAndItsMapsAreLeftOff) {
    dir_.write("wood.png", "not a PNG");
    json doc = textured(triangle());
    doc["materials"][0]["occlusionTexture"] = json::parse(R"({"index": 0})");
    const scene::Scene s = sceneOf(doc);
    EXPECT_EQ(s.loadWarnings, std::vector<std::string>{file() + "materials[0].pbrMetallicRoughness.baseColorTexture: "
                                                       "images[0] wood.png: cannot decode the image (unknown image "
                                                       "type): the map is left off (drawn as without it)"});
    EXPECT_TRUE(s.textures.empty());
    EXPECT_FALSE(s.materials.at(0).texture || s.materials.at(0).occlusionMap);
    doc["images"][0]["uri"] = "data:image/png;base64,iVBO%%%";
    EXPECT_EQ(sceneOf(doc).loadWarnings,
              std::vector<std::string>{file() + "images[0].uri: invalid base64 at character 27 of the data: URI: the map "
                                                "is left off (drawn as without it)"});
    doc["textures"][0]["sampler"] = 2;
    EXPECT_EQ(errorOf(doc), file() + "textures[0].sampler: index 2 out of range (0 samplers)");
}

TEST_F(GltfRefusals, nonFinitePositionsAreRefused) {
    EXPECT_EQ(errorOf(triangle({0, 0, 0, 1, 0, NAN, 0, 1, 0})),
              file() + "meshes[0].primitives[0].attributes.POSITION: accessors[0]: position 1 is not finite");
    EXPECT_EQ(errorOf(triangle({0, 0, 0, 1, 0, 0, INFINITY, 1, 0})),
              file() + "meshes[0].primitives[0].attributes.POSITION: accessors[0]: position 2 is not finite");
}

TEST_F(GltfRefusals, aNodeGraphThatIsNotAForestIsRefused) {
    json doc = triangle();
    doc["nodes"] = json::parse(R"([{"children": [1]}, {"children": [0], "mesh": 0}])");
    EXPECT_EQ(errorOf(doc), file() + "nodes[1]: node 1 is its own ancestor (the node graph has a cycle)");
    doc["nodes"] = json::parse(R"([{"children": [2]}, {"children": [2]}, {"mesh": 0}])");
    doc["scenes"][0]["nodes"] = {0, 1};
    EXPECT_EQ(errorOf(doc), file() + "nodes[1].children[0]: node 2 already has parent nodes[0] (the node graph must be a forest)");
    doc["nodes"] = json::parse(R"([{"children": [0], "mesh": 0}])");
    doc["scenes"][0]["nodes"] = {0};
    EXPECT_EQ(errorOf(doc), file() + "nodes[0].children[0]: node 0 is its own child (the node graph must be a forest)");
    doc["nodes"] = json::parse(R"([{"children": [1]}, {"mesh": 0}])");
    doc["scenes"][0]["nodes"] = {0, 1};
    EXPECT_EQ(errorOf(doc), file() + "scenes[0].nodes[1]: node 1 is a child of nodes[0], not a root");
}

TEST_F(GltfRefusals, accessorsOfTheWrongKindAreRefused) {
    json doc = triangle();
    doc["accessors"][1]["componentType"] = 5126;
    EXPECT_EQ(errorOf(doc), file() + "meshes[0].primitives[0].indices: accessors[1]: an index accessor must be SCALAR of "
                                     "UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, got SCALAR of FLOAT");
    doc = triangle();
    doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 1;
    EXPECT_EQ(errorOf(doc), file() + "meshes[0].primitives[0].attributes.NORMAL: accessors[1]: a NORMAL accessor must be "
                                     "VEC3 of FLOAT, normalized BYTE or normalized SHORT, got SCALAR of UNSIGNED_SHORT");
}

TEST_F(GltfRefusals, aBrokenGlbContainerIsRefused) {
    std::string glb = "glTF";
    glb += std::string("\x01\0\0\0", 4) + std::string("\x14\0\0\0", 4) + std::string(8, '\0');
    EXPECT_EQ(errorOfText(glb, "model.glb"), (dir_.path() / "model.glb").string() +
                                                 ": glTF 1.0 is not supported (GLB version 1); vkphong reads glTF 2.0");
    glb[4] = 2;
    glb[12] = 100;  // a JSON chunk of 100 bytes in a 20-byte file
    EXPECT_EQ(errorOfText(glb, "model.glb"), (dir_.path() / "model.glb").string() +
                                                 ": GLB chunk 0 runs past the end of the file's 20 bytes");
    glb[4] = 7;  // the header's fields are the file's bytes: not quoted
    EXPECT_EQ(errorOfText(glb, "model.glb"), (dir_.path() / "model.glb").string() +
                                                 ": unsupported GLB version (vkphong reads version 2)");
}

TEST_F(GltfRefusals, aGlbWhoseSecondChunkIsNotBinIsRefusedInVkphongsWords) {
    const std::string text = triangle().dump() + std::string((4 - triangle().dump().size() % 4) % 4, ' ');
    const auto word = [](std::uint32_t v) { return std::string{char(v), char(v >> 8), char(v >> 16), char(v >> 24)}; };
    const std::string glb = "glTF" + word(2) + word(std::uint32_t(12 + 8 + text.size() + 12)) + word(std::uint32_t(text.size())) +
                            "JSON" + text + word(4) + "XYZ!" + "0000";
    EXPECT_EQ(errorOfText(glb, "model.glb"), (dir_.path() / "model.glb").string() + ": the second GLB chunk is not a BIN chunk");
    EXPECT_EQ(errorOfText("", "model.glb"), (dir_.path() / "model.glb").string() + ": the file is empty");
}

TEST_F(GltfRefusals, fieldsTinygltfWouldRefuseInItsOwnWordsAreRefusedWithTheirPath) {
    json doc = triangle();
    doc["accessors"][0]["sparse"] = json::parse(R"({"count": 2147483648, "indices": {"bufferView": 1, "componentType": 5123},
                                                    "values": {"bufferView": 0}})");
    EXPECT_EQ(errorOf(doc), file() + "accessors[0].sparse.count: 2147483648 sparse values for 3 elements");
    // (a normalTexture without "index": left off with a warning, see above)
    doc = triangle();  // tinygltf requires a uri of a .gltf's buffer
    doc["buffers"][0].erase("uri");
    EXPECT_EQ(errorOf(doc), file() + "buffers[0]: missing property \"uri\" (only a GLB's buffer 0 may have none)");
    doc = triangle();
    doc["animations"] = json::parse(R"([{"samplers": [{"input": 0, "output": 0}],
                                         "channels": [{"sampler": 0, "target": {"path": "rotation"}}]}])");
    EXPECT_EQ(errorOf(doc), file() + "animations[0].channels[0].target: missing property \"node\"");
    doc["animations"][0]["channels"][0]["sampler"] = 1;
    EXPECT_EQ(errorOf(doc), file() + "animations[0].channels[0].sampler: index 1 out of range (1 samplers in this animation)");
    doc = triangle();  // optional, though tinygltf says it is missing
    doc["skins"] = json::parse(R"([{"joints": [0]}])");
    EXPECT_EQ(errorOf(doc), "(accepted)");
    doc = triangle();
    doc["buffers"][0]["uri"] = "data:application/octet-stream," + std::string(500, 'x');
    EXPECT_EQ(errorOf(doc), file() + "buffers[0].uri: a data: URI that is not base64 (\"data:application/octet-stream\"): "
                                     "only base64 data: URIs are read");
    doc = triangle();
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(std::string(30, 'x'));
    EXPECT_EQ(errorOf(doc), file() + "buffers[0].uri: the data: URI holds 30 bytes, but the buffer's byteLength is 42");
    doc = triangle();
    doc["buffers"][0]["uri"] = "http://example.com/" + std::string(200, 'a') + ".bin";
    EXPECT_EQ(errorOf(doc), file() + "buffers[0].uri: remote URIs are not fetched (\"http://example.com/" + std::string(61, 'a') +
                                     "\"...)");
    doc = triangle();
    doc["accessors"][0]["type"] = std::string(1 << 20, 'V');  // a megabyte of text is not echoed
    EXPECT_EQ(errorOf(doc), file() + "accessors[0].type: unknown accessor type \"" + std::string(80, 'V') + "\"...");
}

TEST_F(GltfRefusals, aSparseIndexReadFromABufferIsNotQuoted) {
    json doc = triangle();
    // Sparse indices from the index view: 0, 1, 2 of a 3-element accessor fit; 7 does not.
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(bytesOf({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 7, 2}));
    doc["accessors"][0]["sparse"] = json::parse(R"({"count": 2, "indices": {"bufferView": 1, "componentType": 5123},
                                                    "values": {"bufferView": 0}})");
    EXPECT_EQ(errorOf(doc), file() + "meshes[0].primitives[0].attributes.POSITION: accessors[0].sparse: indices: element 1: "
                                     "index out of range (3 elements)");
}

TEST_F(GltfRefusals, aWindowsStyleUriIsReadAsItsBaseNameBesideTheModelWithOneWarning) {
    dir_.write("tri.bin", bytesOf({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2}));
    for (const std::string uri : {R"(C:\models\tri.bin)", R"(.\tri.bin)", R"(models\tri.bin)"}) {
        json doc = triangle();
        doc["buffers"][0]["uri"] = uri;
        const auto file = dir_.write("model.gltf", doc.dump());
        const scene::Scene s = scenefile::sceneForModel(file);
        EXPECT_EQ(s.meshes.size(), 1u);
        EXPECT_EQ(s.loadWarnings, std::vector<std::string>{file.string() + ": buffers[0].uri: \"" + uri + "\": no such file; using " +
                                                           (dir_.path() / "tri.bin").string() +
                                                           " (the name's base name beside the model)"});
    }
    json doc = triangle();
    doc["buffers"][0]["uri"] = R"(C:\models\none.bin)";  // no base name beside it either: the name as written
    EXPECT_EQ(errorOf(doc), file() + "buffers[0].uri: " + (dir_.path() / R"(C:\models\none.bin)").string() +
                                     ": No such file or directory");
}

TEST_F(GltfRefusals, aModelFileThatIsNotRegularIsRefusedUnread) {
    test::expectOnlyRegularFilesRead("pipe.glb", [](const std::filesystem::path& p) {
        try {
            (void)scenefile::sceneForModel(p);
        } catch (const SceneError& e) {
            return std::string(e.what());
        }
        return std::string("(accepted)");
    });
}

TEST_F(GltfRefusals, insideASceneTheMessageStartsWithTheSceneFileAndTheImportsPath) {
    json doc = triangle();
    doc["nodes"][0]["mesh"] = 3;
    dir_.write("model.gltf", doc.dump());
    const auto scene = dir_.write("scene.json", R"({"format": "vkphong-scene/1",
        "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]},
        "root": {"children": [{"import": "model.gltf"}]}})");
    EXPECT_EQ(test::loadErrorOf(scene), scene.string() + ": root.children[0].import: " + file() +
                                            "nodes[0].mesh: index 3 out of range (1 meshes)");
}

TEST_F(GltfRefusals, skinsAndMorphTargetsAreDrawnAsTheBaseMeshWithOneWarningEach) {
    json doc = triangle();
    doc["nodes"] = json::parse(R"([{"mesh": 0, "skin": 0, "children": [1]}, {"mesh": 0, "skin": 0}])");
    // tinygltf 2.7 wants inverseBindMatrices, which the specification leaves optional.
    doc["skins"] = json::parse(R"([{"joints": [0], "inverseBindMatrices": 2}])");
    doc["accessors"].push_back(json::parse(R"({"componentType": 5126, "count": 1, "type": "MAT4"})"));
    doc["meshes"][0]["primitives"][0]["targets"] = json::parse(R"([{"POSITION": 0}])");
    const auto file = dir_.write("model.gltf", doc.dump());
    const scene::Scene s = scenefile::sceneForModel(file);
    EXPECT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.loadWarnings, (std::vector<std::string>{
                                  file.string() + ": 2 nodes are skinned: drawn in the bind pose (skins are not supported)",
                                  file.string() + ": 1 mesh has morph targets: drawn as the base mesh (morph targets are "
                                                  "not supported)"}));
}

TEST_F(GltfRefusals, aZeroOrNonFiniteNormalIsReplacedByItsTrianglesNormalWithOneWarning) {
    json doc = triangle();
    const std::string normals = bytesOf({0, 0, 0, 0, 0, 1, NAN, 0, 1}, {});
    doc["buffers"].push_back({{"byteLength", 36}, {"uri", "data:application/octet-stream;base64," + base64(normals)}});
    doc["bufferViews"].push_back({{"buffer", 1}, {"byteLength", 36}});
    doc["accessors"].push_back(json::parse(R"({"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC3"})"));
    doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 2;
    const auto file = dir_.write("model.gltf", doc.dump());
    const scene::Scene s = scenefile::sceneForModel(file);
    ASSERT_EQ(s.meshes.size(), 1u);
    for (const scene::Vertex& v : s.meshes[0].vertices) EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
    EXPECT_EQ(s.loadWarnings, std::vector<std::string>{file.string() + ": 2 vertex normals of zero length or not finite: "
                                                                       "replaced by their triangles' normals"});
}

}  // namespace
}  // namespace vkphong::import
