// Real OBJ files that tinyobjloader-based import refused or misread (issue 20, problems
// 3, 4, 5, 6 and 9), from Debian's assimp-testmodels under /usr/share/assimp/models:
// each test skips, saying so, where the package is not installed.
#include "default_material.h"
#include "obj/obj_import.h"

#include "io/input_file.h"
#include "test_util.h"

#include <gtest/gtest.h>

namespace vkphong::import {
namespace {

const std::filesystem::path kCorpus = "/usr/share/assimp/models";

#define CORPUS_FILE(name, relative)                                                                    \
    const std::filesystem::path name = kCorpus / (relative);                                           \
    if (!std::filesystem::exists(name)) GTEST_SKIP() << name.string() << " is absent (assimp-testmodels)"

ImportedModel import(const std::filesystem::path& file) { return importObj(file, scene::ImportBudget{}); }

std::string importError(const std::filesystem::path& file) {
    try {
        (void)import(file);
    } catch (const ImportError& e) {
        return e.what();
    }
    return "(no error)";
}

const scene::Material& materialOf(const ImportedModel& model, std::size_t geometry) {
    return model.materials.at(model.roots.at(0).geometry.at(geometry).material);
}

// Problem 3: spider.mtl names its images `map_Kd .\wal67ar_small.jpg`.
TEST(ObjCorpus, spiderIsTexturedThroughItsBackslashPaths) {
    CORPUS_FILE(file, "OBJ/spider.obj");
    const ImportedModel model = import(file);
    EXPECT_EQ(model.textures.size(), 5u);
    for (const scene::Material& m : model.materials) EXPECT_TRUE(m.texture) << m.name;
    EXPECT_EQ(model.files.at(2), kCorpus / "OBJ/wal67ar_small.jpg");
    for (const std::string& w : model.warnings) EXPECT_EQ(w.find("map_Kd"), std::string::npos) << w;
}

// Problem 3: its `mtllib cube_mtllib_after_g.mat` names a file the package does not hold.
TEST(ObjCorpus, aMissingMaterialLibraryIsOneWarningAndTheCubeDrawsWithTheDefaultMaterial) {
    CORPUS_FILE(file, "OBJ/cube_mtllib_after_g.obj");
    const ImportedModel model = import(file);
    EXPECT_EQ(model.warnings, std::vector<std::string>{file.string() + ":2: mtllib: " +
                                                       (kCorpus / "OBJ/cube_mtllib_after_g.mat").string() +
                                                       ": No such file or directory; usemtl \"MyMaterial\" drawn with the default material"});
    EXPECT_EQ(materialOf(model, 0).name, defaultModelMaterial().name);
    EXPECT_EQ(model.triangleCount, 12u);
}

// Problem 4: `usemtl Material name with many, many spaces   ` is one name.
TEST(ObjCorpus, materialNamesWithSpacesAreWholeNames) {
    CORPUS_FILE(box, "OBJ/box_mat_with_spaces.obj");
    const ImportedModel model = import(box);
    EXPECT_TRUE(model.warnings.empty()) << model.warnings.front();
    EXPECT_EQ(materialOf(model, 0).name, "Material name with many, many spaces");
    EXPECT_EQ(materialOf(model, 0).kd, glm::vec3(0.2f));

    CORPUS_FILE(plastic, "OBJ/space_in_material_name.obj");
    const ImportedModel concave = import(plastic);
    EXPECT_TRUE(concave.warnings.empty()) << concave.warnings.front();
    EXPECT_EQ(materialOf(concave, 0).name, "Hard Shiny Plastic White");
    test::expectNear(materialOf(concave, 0).kd, glm::vec3(0.141176f, 0.184314f, 0.411765f), 1e-6);
}

// Blender's `newmtl ` and `usemtl ` (no name): that material, as tinyobjloader had it.
TEST(ObjCorpus, anEmptyMaterialNameIsAName) {
    CORPUS_FILE(file, "OBJ/empty_mat.obj");
    const ImportedModel model = import(file);
    EXPECT_TRUE(model.warnings.empty()) << model.warnings.front();
    EXPECT_EQ(materialOf(model, 0).name, "");
    EXPECT_EQ(materialOf(model, 0).ka, glm::vec3(0.0f)) << "the file's Ka, not the default material's";
}

// Problem 5: one face of 936 corners (a quad gone round 234 times), refused before.
TEST(ObjCorpus, aFaceOf936CornersIsTriangulated) {
    CORPUS_FILE(file, "OBJ/box_longline.obj");
    const ImportedModel model = import(file);
    EXPECT_GE(model.triangleCount, 5u * 2u + 2u) << "the other five quads and the long one";
    for (const scene::Vertex& v : model.meshes.at(0).vertices) {
        EXPECT_LE(std::abs(v.position.x), 0.5f);
        EXPECT_LE(std::abs(v.position.y), 0.5f);
    }
}

std::size_t indicesOf(const ImportedModel& model, scene::Primitive p) {
    std::size_t n = 0;
    for (const scene::Mesh& m : model.meshes) n += m.primitive == p ? m.indices.size() : 0;
    return n;
}

// Problem 6: six `l` polylines of four corners (three segments each), six `p` lines of
// four points, six quads; each primitive its own mesh, lines and points without normals.
TEST(ObjCorpus, linesAndPointsAreMeshesOfTheirPrimitive) {
    CORPUS_FILE(lines, "OBJ/testline.obj");
    const ImportedModel l = import(lines);
    ASSERT_EQ(l.meshes.size(), 1u);
    EXPECT_EQ(l.meshes[0].primitive, scene::Primitive::Lines);
    EXPECT_EQ(l.meshes[0].indices.size(), 6u * 3u * 2u);
    for (const scene::Vertex& v : l.meshes[0].vertices) EXPECT_EQ(v.normal, glm::vec3(0.0f));
    EXPECT_EQ(l.meshNames, std::vector<std::string>{"lines without a material"});

    CORPUS_FILE(points, "OBJ/testpoints.obj");
    const ImportedModel p = import(points);
    ASSERT_EQ(p.meshes.size(), 1u);
    EXPECT_EQ(p.meshes[0].primitive, scene::Primitive::Points);
    EXPECT_EQ(p.meshes[0].indices.size(), 24u);
    EXPECT_EQ(p.meshes[0].vertices.size(), 8u) << "the cube's corners, each once";

    CORPUS_FILE(mixed, "OBJ/testmixed.obj");
    const ImportedModel m = import(mixed);
    ASSERT_EQ(m.meshes.size(), 3u);
    EXPECT_EQ(indicesOf(m, scene::Primitive::Lines), 36u);
    EXPECT_EQ(indicesOf(m, scene::Primitive::Points), 24u);
    EXPECT_EQ(indicesOf(m, scene::Primitive::Triangles), 36u);
    EXPECT_EQ(m.triangleCount, 18u + 24u + 12u) << "segments and points count as triangles do";
}

TEST(ObjCorpus, aPointCloudOfBareVerticesDrawsThemAsPoints) {
    CORPUS_FILE(file, "OBJ/point_cloud.obj");
    const ImportedModel model = import(file);
    ASSERT_EQ(model.meshes.size(), 1u);
    EXPECT_EQ(model.meshes[0].primitive, scene::Primitive::Points);
    EXPECT_EQ(model.meshes[0].indices.size(), 3u);
    EXPECT_EQ(model.warnings, std::vector<std::string>{file.string() + ": no faces, lines or points; its 3 vertices are drawn as points"});
}

// Problem 9: it was "no faces with area".
TEST(ObjCorpus, utf16FilesAreNamedAsSuchInBothByteOrders) {
    CORPUS_FILE(file, "OBJ/box_UTF16BE.obj");
    EXPECT_EQ(importError(file), file.string() + ": the file is UTF-16 (big-endian) text; OBJ files are read as UTF-8 or ASCII");
    std::string bytes = io::readInputFile(file);
    for (std::size_t i = 0; i + 1 < bytes.size(); i += 2) std::swap(bytes[i], bytes[i + 1]);
    const test::TempDir dir;
    const auto le = dir.write("box_UTF16LE.obj", bytes);
    EXPECT_EQ(importError(le), le.string() + ": the file is UTF-16 (little-endian) text; OBJ files are read as UTF-8 or ASCII");
}

// Problem 9: it was tinyobjloader's "Failed parse `f' line(e.g. zero value for face index. line 28.)".
TEST(ObjCorpus, malformedObjIsRefusedAtItsLineInVkphongsWords) {
    CORPUS_FILE(file, "invalid/malformed.obj");
    EXPECT_EQ(importError(file), file.string() + ":23: vertex index \"12\" out of range (8 vertices in the file)");
    CORPUS_FILE(empty, "invalid/empty.obj");
    EXPECT_EQ(importError(empty), empty.string() + ": the OBJ file has no faces, lines or points");
}

}  // namespace
}  // namespace vkphong::import
