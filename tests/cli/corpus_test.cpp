// Every OBJ, glTF and GLB file of Debian's assimp-testmodels (/usr/share/assimp/models:
// real files from many tools and years, good and broken) captured as a user would, each
// with its expected outcome: drawn, with a range of non-background pixels at 96x96, or
// refused with a message holding the given words. A regression on any real file shows
// here; a corpus file without a row fails, so a new package version is looked at.
// The ranges are about +-20% around the count of a capture looked at (issue 20).
#include "cli_fixture.h"

#include <algorithm>
#include <set>

namespace vkphong::test {
namespace {

const fs::path kCorpus = "/usr/share/assimp/models";

enum Kind { Renders, Refused };

struct Outcome {
    const char* file;  // relative to kCorpus
    Kind kind;
    int minPixels, maxPixels;  // Renders: pixels unlike the background (black), of 96 x 96
    const char* message;       // Refused: words the one-line error holds
};

const Outcome kOutcomes[] = {
    {"OBJ/WusonOBJ.obj", Renders, 968, 1454, ""},  // 1211 drawn when looked at
    {"OBJ/box.obj", Renders, 3663, 5495, ""},  // 4579 drawn when looked at, 1 warning
    {"OBJ/box_UTF16BE.obj", Refused, 0, 0, R"(the file is UTF-16 (big-endian) text; OBJ files are read as UTF-8 or ASCII)"},
    {"OBJ/box_longline.obj", Renders, 3663, 5495, ""},  // 4579 drawn when looked at, 1 warning
    {"OBJ/box_mat_with_spaces.obj", Renders, 3663, 5495, ""},  // 4579 drawn when looked at
    {"OBJ/box_without_lineending.obj", Renders, 3663, 5495, ""},  // 4579 drawn when looked at, 1 warning
    {"OBJ/concave_polygon.obj", Renders, 526, 790, ""},  // 658 drawn when looked at
    {"OBJ/cube_mtllib_after_g.obj", Renders, 3663, 5495, ""},  // 4579 drawn when looked at, 1 warning
    {"OBJ/cube_usemtl.obj", Renders, 3663, 5495, ""},  // 4579 drawn when looked at, 1 warning
    {"OBJ/cube_with_vertexcolors.obj", Renders, 3663, 5495, ""},  // 4579 drawn when looked at
    {"OBJ/cube_with_vertexcolors_uni.obj", Renders, 3663, 5495, ""},  // 4579 drawn when looked at
    {"OBJ/empty_mat.obj", Renders, 2001, 3003, ""},  // 2502 drawn when looked at
    {"OBJ/multiple_spaces.obj", Renders, 2022, 3034, ""},  // 2528 drawn when looked at
    {"OBJ/number_formats.obj", Refused, 0, 0, R"(vkphong: error: /usr/share/assimp/models/OBJ/number_formats.obj:11: "3.1+e2" is not a numb)"},
    {"OBJ/point_cloud.obj", Renders, 3, 3, ""},  // three bare vertices drawn as 1-pixel points
    {"OBJ/regr01.obj", Renders, 2177, 3267, ""},  // 2722 drawn when looked at, 1 warning
    {"OBJ/regr_3429812.obj", Renders, 64, 97, ""},  // one quad facing away from the world lights: lit by the camera light kit (80 pixels)
    {"OBJ/space_in_material_name.obj", Renders, 526, 790, ""},  // 658 drawn when looked at
    {"OBJ/spider.obj", Renders, 707, 1061, ""},  // 884 drawn when looked at, 1 warning
    {"OBJ/testline.obj", Renders, 408, 614, ""},  // 511 drawn when looked at, 1 warning
    {"OBJ/testmixed.obj", Renders, 3766, 5650, ""},  // 4708 drawn when looked at, 1 warning
    {"OBJ/testpoints.obj", Renders, 6, 10, ""},  // 8 drawn when looked at, 1 warning
    {"glTF/BoxTextured-glTF-Binary/BoxTextured.glb", Refused, 0, 0, R"(glTF 1.0 is not supported (GLB version 1); vkphong reads glTF 2.0)"},
    {"glTF/BoxTextured-glTF-Embedded/BoxTextured.gltf", Refused, 0, 0, R"(glTF 1.0 is not supported (asset.version "1.0"); vkphong reads glTF 2.0)"},
    {"glTF/BoxTextured-glTF-MaterialsCommon/BoxTextured.gltf", Refused, 0, 0, R"(glTF 1.0 is not supported (asset.version "1.0"); vkphong reads glTF 2.0)"},
    {"glTF/BoxTextured-glTF/BoxTextured.gltf", Refused, 0, 0, R"(glTF 1.0 is not supported (asset.version "1.0"); vkphong reads glTF 2.0)"},
    {"glTF/CesiumMilkTruck/CesiumMilkTruck.gltf", Refused, 0, 0, R"(glTF 1.0 is not supported (asset.version 1); vkphong reads glTF 2.0)"},
    {"glTF/IncorrectVertexArrays/Cube_v1.gltf", Refused, 0, 0, R"(glTF 1.0 is not supported (asset.version "1.0"); vkphong reads glTF 2.0)"},
    {"glTF/TwoBoxes/TwoBoxes.gltf", Refused, 0, 0, R"(glTF 1.0 is not supported (asset.version "1.0"); vkphong reads glTF 2.0)"},
    {"glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb", Renders, 1709, 2565, ""},  // 2137 drawn when looked at
    {"glTF2/BoxBadNormals-glTF-Binary/BoxBadNormals.glb", Renders, 3663, 5495, ""},  // 4579 drawn when looked at, 1 warning
    {"glTF2/BoxTexcoords-glTF/boxTexcoords.gltf", Renders, 3663, 5495, ""},  // 4579 drawn when looked at
    {"glTF2/BoxTextured-glTF-Binary/BoxTextured.glb", Renders, 3663, 5495, ""},  // 4579 drawn when looked at
    {"glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf", Renders, 3663, 5495, ""},  // 4579 drawn when looked at
    {"glTF2/BoxTextured-glTF-pbrSpecularGlossiness/BoxTextured.gltf", Renders, 3663, 5495, ""},  // 4579 drawn when looked at, 1 warning
    {"glTF2/BoxTextured-glTF-techniqueWebGL/BoxTextured.gltf", Refused, 0, 0, R"(extensionsRequired[0]: the file requires extension KHR_technique_webgl, which vkphong does)"},
    {"glTF2/BoxTextured-glTF/BoxTextured.gltf", Renders, 3663, 5495, ""},  // 4579 drawn when looked at
    {"glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", Refused, 0, 0, R"(meshes[0].primitives[0].attributes.POSITION: accessors[2]: position 0 is not finite)"},
    {"glTF2/ClearCoat-glTF/ClearCoatTest.gltf", Renders, 1033, 1551, ""},  // 1292 drawn when looked at, 1 warning
    {"glTF2/IncorrectVertexArrays/Cube.gltf", Renders, 2071, 3107, ""},  // 2589 drawn when looked at
    {"glTF2/IndexOutOfRange/AllIndicesOutOfRange.gltf", Refused, 0, 0, R"(meshes[0].primitives[0].indices: accessors[0]: element 0: index out of range (24 vertices))"},
    {"glTF2/IndexOutOfRange/IndexOutOfRange.gltf", Renders, 3277, 4917, ""},  // a box less the triangle whose index is past the vertices (4097 drawn when looked at, 1 warning)
    {"glTF2/MissingBin/BoxTextured.gltf", Refused, 0, 0, R"(buffers[0].uri: /usr/share/assimp/models/glTF2/MissingBin/BoxTextured0.bin: No such file o)"},
    {"glTF2/RecursiveNodes/RecursiveNodes.gltf", Refused, 0, 0, R"(nodes[1]: node 1 is its own ancestor (the node graph has a cycle))"},
    {"glTF2/SchemaFailures/sceneWrongType.gltf", Refused, 0, 0, R"(scene: expected a non-negative integer, got a string)"},
    {"glTF2/TestNoRootNode/NoScene.gltf", Refused, 0, 0, R"(scene: index 0 out of range (0 scenes))"},
    {"glTF2/TestNoRootNode/SceneWithoutNodes.gltf", Refused, 0, 0, R"(the model draws nothing: its scene holds no nodes)"},
    {"glTF2/cameras/Cameras.gltf", Renders, 2670, 4006, ""},  // 3338 drawn when looked at
    {"glTF2/draco/2CylinderEngine.gltf", Refused, 0, 0, R"(extensionsRequired[0]: the file requires extension KHR_draco_mesh_compression, which vkpho)"},
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_00.gltf", Renders, 198, 298, ""},  // 248 drawn when looked at
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_01.gltf", Renders, 166, 250, ""},  // 208 drawn when looked at
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_02.gltf", Renders, 166, 250, ""},  // 208 drawn when looked at
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_03.gltf", Renders, 166, 250, ""},  // 208 drawn when looked at
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_04.gltf", Renders, 2332, 3499, ""},  // 2915 drawn when looked at
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_05.gltf", Renders, 2332, 3499, ""},  // 2915 drawn when looked at
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_06.gltf", Renders, 2332, 3499, ""},  // 2915 drawn when looked at
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_07.gltf", Renders, 198, 298, ""},  // 248 drawn when looked at
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_08.gltf", Renders, 166, 250, ""},  // 208 drawn when looked at
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_09.gltf", Renders, 166, 250, ""},  // 208 drawn when looked at
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_10.gltf", Renders, 166, 250, ""},  // 208 drawn when looked at
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_11.gltf", Renders, 2332, 3499, ""},  // 2915 drawn when looked at
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_12.gltf", Renders, 2332, 3499, ""},  // 2915 drawn when looked at
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_13.gltf", Renders, 2332, 3499, ""},  // 2915 drawn when looked at
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_14.gltf", Renders, 2332, 3499, ""},  // 2915 drawn when looked at
    {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_15.gltf", Renders, 2332, 3499, ""},  // 2915 drawn when looked at
    {"glTF2/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf", Renders, 3663, 5495, ""},  // 4579 drawn when looked at, 2 warnings
    {"glTF2/issue_3269/texcoord_crash.gltf", Renders, 2206, 3310, ""},  // 2758 drawn when looked at
    {"glTF2/simple_skin/simple_skin.gltf", Renders, 1844, 2767, ""},  // 2305 drawn when looked at, 1 warning
    {"glTF2/textureTransform/TextureTransformTest.gltf", Renders, 1880, 2821, ""},  // 2350 drawn when looked at
    {"glTF2/wrongTypes/badArray.gltf", Refused, 0, 0, R"(meshes[0].primitives: expected a non-empty array, got an object)"},
    {"glTF2/wrongTypes/badExtension.gltf", Renders, 3663, 5495, ""},  // 4579 drawn when looked at, 1 warning
    {"glTF2/wrongTypes/badNumber.gltf", Renders, 3663, 5495, ""},  // a normalTexture without "index", left off with a warning (4579 drawn when looked at)
    {"glTF2/wrongTypes/badObject.gltf", Refused, 0, 0, R"(materials[0].pbrMetallicRoughness: expected an object, got an array)"},
    {"glTF2/wrongTypes/badString.gltf", Renders, 3663, 5495, ""},  // 4579 drawn when looked at
    {"glTF2/wrongTypes/badUint.gltf", Renders, 3663, 5495, ""},  // a baseColorTexture of index -1, left off with a warning (4579 drawn when looked at)
    {"invalid/empty.obj", Refused, 0, 0, R"(the OBJ file has no faces, lines or points)"},
    {"invalid/malformed.obj", Refused, 0, 0, R"(vkphong: error: /usr/share/assimp/models/invalid/malformed.obj:23: vertex index "12" out o)"},
    {"invalid/malformed2.obj", Renders, 3663, 5495, ""},  // 4579 drawn when looked at, 2 warnings
};

std::ostream& operator<<(std::ostream& out, const Outcome& o) { return out << o.file; }

class Corpus : public Cli, public ::testing::WithParamInterface<Outcome> {
protected:
    void SetUp() override {
        Cli::SetUp();
        if (!fs::exists(kCorpus)) GTEST_SKIP() << kCorpus << " is absent: install assimp-testmodels (scripts/install-deps.sh)";
    }
};

int drawnPixels(const Image& image) {
    int n = 0;
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) n += image.rgba[i] || image.rgba[i + 1] || image.rgba[i + 2];
    return n;
}

TEST_P(Corpus, capturesAsTheTableSays) {
    const Outcome& o = GetParam();
    const fs::path out = dir / "out.png";
    const RunResult r = vkphong({"capture", (kCorpus / o.file).string(), "-o", out.string(), "--width", "96", "--height", "96"});
    if (o.kind == Refused) {
        expectFailure(r, 2, o.message);
        EXPECT_FALSE(fs::exists(out));
        return;
    }
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err.find("validation:"), std::string::npos) << r.err;
    const int n = drawnPixels(readPng(out.string()));
    EXPECT_GE(n, o.minPixels);
    EXPECT_LE(n, o.maxPixels);
}

INSTANTIATE_TEST_SUITE_P(AssimpTestModels, Corpus, ::testing::ValuesIn(kOutcomes), [](const auto& param) {
    std::string name = param.param.file;
    std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
    return name;
});

TEST(CorpusTable, everyModelFileOfTheCorpusHasARow) {
    if (!fs::exists(kCorpus)) GTEST_SKIP() << kCorpus << " is absent: install assimp-testmodels (scripts/install-deps.sh)";
    std::set<std::string> rows;
    for (const Outcome& o : kOutcomes) rows.insert(o.file);
    for (const auto& entry : fs::recursive_directory_iterator(kCorpus)) {
        std::string ext = entry.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        if (ext != ".obj" && ext != ".gltf" && ext != ".glb") continue;
        EXPECT_TRUE(rows.count(fs::relative(entry.path(), kCorpus).string())) << entry.path() << " has no expected outcome";
    }
}

}  // namespace
}  // namespace vkphong::test
