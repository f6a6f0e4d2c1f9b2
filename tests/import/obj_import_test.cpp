// OBJ files as real files are (tests/data/obj): usemtl groups with their .mtl materials
// and map_Kd textures, texture coordinates and vertex colours, repaired normals, dropped
// faces, concave polygons ear clipped, relative indices, limits and refusals naming the
// file, and files written by a third-party exporter (assimp).
#include "default_material.h"
#include "scenefile/loader.h"
#include "scenefile/model_scene.h"
#include "import/obj/obj.h"
#include "obj/obj_import.h"

#include "gltf_data.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <sys/stat.h>

namespace vkphong::import {
namespace {

using test::expectNear;
using Files = std::vector<std::filesystem::path>;

std::filesystem::path objData(const std::string& name) {
    return std::filesystem::path(VKPHONG_TEST_DATA_DIR) / "obj" / name;
}

ImportedModel import(const std::filesystem::path& file, const scene::Limits& limits = {}, std::size_t trianglesSoFar = 0) {
    return importObj(file, scene::ImportBudget{limits, 0, 0, trianglesSoFar, 1});
}

std::string importError(const std::filesystem::path& file, const scene::Limits& limits = {}, std::size_t trianglesSoFar = 0) {
    try {
        (void)import(file, limits, trianglesSoFar);
    } catch (const ImportError& e) {
        return e.what();
    }
    return "(no error)";
}

using Triangle = std::array<scene::Vertex, 3>;

std::vector<Triangle> triangles(const scene::Mesh& mesh) {
    std::vector<Triangle> out;
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        out.push_back({mesh.vertices.at(mesh.indices[i]), mesh.vertices.at(mesh.indices[i + 1]),
                       mesh.vertices.at(mesh.indices[i + 2])});
    }
    return out;
}

glm::dvec3 doubledArea(const Triangle& t) {  // twice the area along the normal
    return glm::cross(glm::dvec3(t[1].position - t[0].position), glm::dvec3(t[2].position - t[0].position));
}

// The warnings zero_normals.obj and degenerate.obj give, after "FILE: ".
const std::string kRepaired = "3 vertex normals were zero or not finite and were replaced by their faces' normals";
const std::string kDropped = "5 faces without area (repeated or collinear corners) were dropped";

const scene::Mesh& onlyMesh(const ImportedModel& model) {
    EXPECT_EQ(model.meshes.size(), 1u);
    return model.meshes.at(0);
}

TEST(ImportObj, zeroVertexNormalsAreReplacedByTheirFacesNormalsInOneWarning) {
    const std::filesystem::path file = objData("zero_normals.obj");
    const ImportedModel model = import(file);  // refused with "normal 1 is zero" before
    const std::vector<Triangle> t = triangles(onlyMesh(model));
    ASSERT_EQ(t.size(), 2u);
    const double r = 1.0 / std::sqrt(2.0);
    expectNear(t[0][0].normal, glm::dvec3(0, -r, r), 1e-6);
    expectNear(t[0][1].normal, glm::dvec3(0, -r, r), 1e-6);
    expectNear(t[0][2].normal, glm::dvec3(0, 0, 1), 1e-6);  // vn 4, good: normalised
    for (const scene::Vertex& v : t[1]) expectNear(v.normal, glm::dvec3(r, 0, r), 1e-6);
    EXPECT_EQ(model.warnings, std::vector<std::string>{file.string() + ": " + kRepaired});
}

TEST(ImportObj, facesWithoutAreaAreDroppedAndCountedInOneWarning) {
    const std::filesystem::path file = objData("degenerate.obj");
    const ImportedModel model = import(file);
    const std::vector<Triangle> t = triangles(onlyMesh(model));
    ASSERT_EQ(t.size(), 2u);
    for (const Triangle& tri : t) EXPECT_DOUBLE_EQ(glm::length(doubledArea(tri)), 1.0);
    expectNear(t[1][0].position, glm::vec3(0, 0, 1), 0.0);  // "f 6 7 7 8" is the triangle 6 7 8
    expectNear(t[1][2].position, glm::vec3(0, 1, 1), 0.0);
    EXPECT_EQ(model.warnings, std::vector<std::string>{file.string() + ": " + kDropped});
    EXPECT_EQ(model.triangleCount, 2u);
}

TEST(ImportObj, aFileOfOnlyFlatFacesIsRefused) {
    const std::filesystem::path file = objData("only_degenerate.obj");
    EXPECT_EQ(importError(file), file.string() + ": no faces with area in the OBJ file");
    EXPECT_THROW((void)loadObj(file), std::runtime_error);
}

// The U of concave_u.obj in its own plane: a along (1, 0, 0), b along (0, 0.6, 0.8).
glm::dvec2 inUPlane(const glm::dvec3& p) { return {p.x, glm::dot(p, glm::dvec3(0, 0.6, 0.8))}; }

// [0, 3] x [0, 2] without the notch (1, 2) x (1, 2], edges included (to rounding).
bool inU(const glm::dvec2& p) {
    constexpr double e = 1e-5;
    const bool inBox = p.x > -e && p.x < 3 + e && p.y > -e && p.y < 2 + e;
    const bool inNotch = p.x > 1 + e && p.x < 2 - e && p.y > 1 + e;
    return inBox && !inNotch;
}

TEST(ImportObj, aConcavePolygonIsEarClippedInsideItsOutlineInItsPlane) {
    const ImportedModel model = import(objData("concave_u.obj"));
    const std::vector<Triangle> t = triangles(onlyMesh(model));
    ASSERT_EQ(t.size(), 6u) << "n - 2 triangles for 8 corners";
    const glm::dvec3 normal(0, -0.8, 0.6);  // (1, 0, 0) x (0, 0.6, 0.8)
    double area = 0.0;
    for (const Triangle& tri : t) {
        const glm::dvec3 n = doubledArea(tri);
        area += glm::length(n) / 2.0;
        EXPECT_GT(glm::dot(n, normal), 0.0) << "wound as the polygon";
        for (const scene::Vertex& v : tri) expectNear(v.normal, normal, 1e-6);
        for (int i = 0; i <= 10; ++i) {  // points all over the triangle, its edges included
            for (int j = 0; i + j <= 10; ++j) {
                const glm::dvec3 a(tri[0].position), b(tri[1].position), c(tri[2].position);
                const glm::dvec3 p = a + (i / 10.0) * (b - a) + (j / 10.0) * (c - a);
                EXPECT_TRUE(inU(inUPlane(p))) << "outside the U: " << p.x << " " << p.y << " " << p.z;
            }
        }
    }
    EXPECT_NEAR(area, 3.0 * 2.0 - 1.0 * 1.0, 1e-5);
}

TEST(ImportObj, aConcaveQuadIsSplitAlongTheDiagonalInsideIt) {
    const std::vector<Triangle> t = triangles(onlyMesh(import(objData("concave_dart.obj"))));
    ASSERT_EQ(t.size(), 2u);
    double area = 0.0;
    for (const Triangle& tri : t) {
        const glm::dvec3 n = doubledArea(tri);
        EXPECT_GT(n.z, 0.0) << "a triangle outside the dart is wound the other way";
        area += glm::length(n) / 2.0;
    }
    EXPECT_DOUBLE_EQ(area, 3.0);  // the shoelace formula: (0 + 8 - 2 + 0) / 2
}

// A 2 x 1 rectangle with a corner in the middle of its bottom edge: no ear there, and
// the flat triangle it would end in is left out, not counted as a dropped face.
TEST(ImportObj, aStraightCornerOfAPolygonCostsNoAreaAndNoWarning) {
    const test::TempDir dir;
    const ImportedModel model =
        import(dir.write("straight.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nf 1 2 3 4 5\n"));
    double area = 0.0;
    for (const Triangle& t : triangles(onlyMesh(model))) area += glm::length(doubledArea(t)) / 2.0;
    EXPECT_DOUBLE_EQ(area, 2.0);
    EXPECT_TRUE(model.warnings.empty());
}

// Issue 20 problem 5: tinyobjloader kept a face's corner count in a byte and refused
// past 255; a 300-gon is 298 triangles covering its area.
TEST(ImportObj, aFaceOfThreeHundredCornersIsEarClippedAsAnyOther) {
    const test::TempDir dir;
    std::ostringstream text;
    text.precision(17);
    constexpr int n = 300;
    for (int k = 0; k < n; ++k) {
        const double a = k * 2 * std::numbers::pi / n;
        text << "v " << std::cos(a) << ' ' << std::sin(a) << " 0\n";
    }
    text << 'f';
    for (int k = 1; k <= n; ++k) text << ' ' << k;
    const ImportedModel model = import(dir.write("circle.obj", text.str() + "\n"));
    const std::vector<Triangle> t = triangles(onlyMesh(model));
    ASSERT_EQ(t.size(), std::size_t(n - 2));
    double area = 0.0;
    for (const Triangle& tri : t) area += glm::length(doubledArea(tri)) / 2.0;
    EXPECT_NEAR(area, n / 2.0 * std::sin(2 * std::numbers::pi / n), 1e-5);  // the regular n-gon's
    EXPECT_TRUE(model.warnings.empty());
}

TEST(ImportObj, negativeIndicesCountBackFromTheLastElementDefined) {
    const std::vector<Triangle> t = triangles(onlyMesh(import(objData("negative.obj"))));
    ASSERT_EQ(t.size(), 2u);
    const std::array<glm::vec3, 3> first{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}};
    const std::array<glm::vec2, 3> uv{{{0, 1}, {1, 1}, {0, 0}}};  // vt (0,0), (1,0), (0,1) flipped
    for (std::size_t k = 0; k < 3; ++k) {
        expectNear(t[0][k].position, first[k], 0.0);
        expectNear(t[0][k].uv, uv[k], 0.0);
        expectNear(t[0][k].normal, glm::vec3(0, 0, 1), 0.0);
        expectNear(t[1][k].position, first[k] + glm::vec3(5, 0, 0), 0.0);
    }
}

void expectMaterial(const scene::Material& m, const std::string& name, glm::vec3 ka, glm::vec3 kd, glm::vec3 ks, glm::vec3 ke,
                    float shininess) {
    EXPECT_EQ(m.name, name);
    expectNear(m.ka, ka, 1e-7);
    expectNear(m.kd, kd, 1e-7);
    expectNear(m.ks, ks, 1e-7);
    expectNear(m.ke, ke, 1e-7);
    EXPECT_FLOAT_EQ(m.shininess, shininess);
    EXPECT_FALSE(m.kaFollowsKd) << "Ka is the file's";
    EXPECT_FALSE(m.texture);
}

TEST(ImportObj, eachMaterialsFacesAreAnItemOfGeometryWithTheMtlColours) {
    const std::filesystem::path file = objData("two_materials.obj");
    const ImportedModel model = import(file);
    ASSERT_EQ(model.roots.size(), 1u);
    const scene::Node& node = model.roots[0];
    EXPECT_EQ(node.name, "two_materials");
    ASSERT_EQ(model.materials.size(), 3u);  // the file's, then the default
    expectMaterial(model.materials[0], "red", {0.1, 0.05, 0.05}, {0.8, 0.1, 0.1}, glm::vec3(0.5f), glm::vec3(0), 64);
    expectMaterial(model.materials[1], "glow", {0, 0.125, 0}, {1, 0.25, 0}, glm::vec3(0.25f), {0.2, 0.4, 0.6},
                   kMaxShininess);
    EXPECT_EQ(model.materials[2].name, defaultModelMaterial().name);
    ASSERT_EQ(node.geometry.size(), 3u);
    const std::array<std::uint32_t, 3> material{2, 0, 1};  // before any usemtl, red, glow
    const std::array<std::size_t, 3> triangleCount{1, 2, 3};
    for (std::size_t g = 0; g < 3; ++g) {
        EXPECT_EQ(node.geometry[g].material, material[g]) << g;
        const scene::Mesh& mesh = model.meshes.at(node.geometry[g].mesh);
        EXPECT_EQ(mesh.indices.size(), 3 * triangleCount[g]) << g;
        EXPECT_TRUE(mesh.twoSided);
    }
    EXPECT_EQ(model.meshes.size(), 3u);
    EXPECT_EQ(model.meshNames, (std::vector<std::string>{"faces without a material", "usemtl red", "usemtl glow"}));
    EXPECT_EQ(model.files, (Files{file, objData("two_materials.mtl")}));
    EXPECT_EQ(model.triangleCount, 6u);
    EXPECT_EQ(model.geometryCount, 3u);
    EXPECT_TRUE(model.warnings.empty());
}

TEST(ImportObj, mapKdIsATextureLoadedOnceAndTextureCoordinatesAreFlipped) {
    const std::filesystem::path file = objData("textured.obj");
    const ImportedModel model = import(file);
    ASSERT_EQ(model.textures.size(), 1u) << "two materials name mtl/checker.png";
    const scene::Texture& tex = model.textures[0];
    EXPECT_EQ(tex.width, 2u);
    EXPECT_EQ(tex.height, 2u);
    EXPECT_EQ(tex.rgba, (std::vector<std::uint8_t>{255, 0, 0, 255, 0, 255, 0, 255,  // top row: red, green
                                                   0, 0, 255, 255, 255, 255, 255, 128}));
    EXPECT_EQ(tex.name, objData("mtl/checker.png").string());
    ASSERT_EQ(model.materials.size(), 2u);
    for (const scene::Material& m : model.materials) {
        EXPECT_EQ(m.texture, scene::TextureMap{0}) << m.name;
        EXPECT_FALSE(m.kaFollowsKd);
    }
    expectNear(model.materials[0].ka, glm::vec3(0.2f), 1e-7);
    expectNear(model.materials[1].kd, glm::vec3(0.5f), 1e-7);
    EXPECT_EQ(model.files, (Files{file, objData("mtl/textured.mtl"), objData("mtl/checker.png")}));
    const std::vector<Triangle> quad = triangles(model.meshes.at(0));
    ASSERT_EQ(quad.size(), 2u);
    for (const Triangle& t : quad) {
        for (const scene::Vertex& v : t) {
            expectNear(v.uv, glm::vec2(v.position.x, 1.0f - v.position.y), 0.0);  // vt = (x, y) there
            expectNear(glm::vec3(v.color), glm::vec3(1), 0.0);  // white: the file has no vertex colours
        }
    }
    const std::vector<Triangle> again = triangles(model.meshes.at(1));
    ASSERT_EQ(again.size(), 1u);
    expectNear(again[0][1].uv, glm::vec2(1.0f, 0.75f), 0.0);  // vt 1 0.25
}

// Files exported on Windows: `mtllib` and `map_Kd` names with drive letters or backslashes.
// A relative name's backslashes are separators (issue 20 problem 3); a name with a drive
// letter is read as its base name, with a warning.
TEST(ImportObj, windowsStyleMtllibAndMapKdNamesAreReadAsTheirPathsOrBaseNames) {
    const test::TempDir dir;
    std::filesystem::create_directories(dir.path() / "looks");
    std::filesystem::copy_file(objData("mtl/checker.png"), dir.path() / "looks/checker.png");  // beside the .mtl
    dir.write("looks/looks.mtl", "newmtl wood\nKd 1 1 1\nmap_Kd C:\\Users\\me\\checker.png\n");
    const auto file = dir.write("m.obj", "mtllib .\\looks\\looks.mtl\nusemtl wood\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\n");
    const ImportedModel model = import(file);
    EXPECT_EQ(model.textures.size(), 1u);
    const std::filesystem::path mtl = dir.path() / "looks/looks.mtl";
    EXPECT_EQ(model.files, (Files{file, mtl, dir.path() / "looks/checker.png"}));
    EXPECT_EQ(model.warnings, (std::vector<std::string>{mtl.string() + ":3: map_Kd of \"wood\": \"C:\\Users\\me\\checker.png\": "
                                                        "no such file; using " + (dir.path() / "looks/checker.png").string() +
                                                        " (the name's base name beside the model)"}));
}

TEST(ImportObj, vertexColoursAreReadAndClamped) {
    const std::vector<Triangle> t = triangles(onlyMesh(import(objData("colours.obj"))));
    ASSERT_EQ(t.size(), 1u);
    expectNear(glm::vec3(t[0][0].color), glm::vec3(1, 0, 0), 0.0);
    expectNear(glm::vec3(t[0][1].color), glm::vec3(0, 1, 0), 0.0);
    expectNear(glm::vec3(t[0][2].color), glm::vec3(0, 0, 1), 0.0);
}

// Issue 20 problem 3: what f3d, assimp and Blender do, not a refusal.
TEST(ImportObj, aMissingMaterialLibraryIsOneWarningNamingItAndTheDefaultMaterialDraws) {
    const std::filesystem::path file = objData("missing_mtl.obj");
    const ImportedModel model = import(file);
    EXPECT_EQ(model.warnings, std::vector<std::string>{file.string() + ":1: mtllib: " + objData("nowhere.mtl").string() +
                                                       ": No such file or directory"});
    ASSERT_EQ(model.materials.size(), 1u);
    EXPECT_EQ(model.materials[0].name, defaultModelMaterial().name);
    EXPECT_EQ(model.files, Files{file});
    EXPECT_EQ(model.triangleCount, 1u);
}

TEST(ImportObj, aMissingMapKdImageIsOneWarningNamingItAndTheMaterialDrawsUntextured) {
    const std::filesystem::path file = objData("missing_image.obj");
    const ImportedModel model = import(file);
    EXPECT_EQ(model.warnings, std::vector<std::string>{objData("missing_image.mtl").string() + ":3: map_Kd of \"painted\": " +
                                                       objData("nowhere.png").string() +
                                                       ": No such file or directory; the material is drawn untextured"});
    ASSERT_EQ(model.materials.size(), 1u);
    EXPECT_EQ(model.materials[0].name, "painted");
    EXPECT_FALSE(model.materials[0].texture);
    EXPECT_TRUE(model.textures.empty());
}

TEST(ImportObj, aMapKdImageThatDoesNotDecodeIsOneWarningAndTheMaterialDrawsUntextured) {
    const test::TempDir dir;
    dir.write("bad.png", "not a PNG at all");
    dir.write("m.mtl", "newmtl a\nmap_Kd bad.png\n");
    const auto file = dir.write("m.obj", "mtllib m.mtl\nusemtl a\n" + std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
    const ImportedModel model = import(file);
    ASSERT_EQ(model.warnings.size(), 1u);
    const std::string& w = model.warnings[0];
    EXPECT_EQ(w.rfind((dir.path() / "m.mtl").string() + ":2: map_Kd of \"a\": " + (dir.path() / "bad.png").string(), 0), 0u) << w;
    EXPECT_TRUE(w.ends_with("; the material is drawn untextured")) << w;
    EXPECT_FALSE(model.materials.at(0).texture);
}

TEST(ImportObj, aMapKdImageThatIsNotARegularFileIsStillRefused) {
    const test::TempDir dir;
    ASSERT_EQ(::mkfifo((dir.path() / "fifo.png").c_str(), 0600), 0);
    dir.write("m.mtl", "newmtl a\nmap_Kd fifo.png\n");
    const auto file = dir.write("m.obj", "mtllib m.mtl\nusemtl a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const std::string message = importError(file);
    EXPECT_NE(message.find("not a regular file (a FIFO)"), std::string::npos) << message;
}

TEST(ImportObj, aMaterialLibraryThatIsNotARegularFileIsRefusedWithoutOpeningIt) {
    const test::TempDir dir;
    ASSERT_EQ(::mkfifo((dir.path() / "looks.mtl").c_str(), 0600), 0);  // opening it would block
    const auto file = dir.write("tri.obj", "mtllib looks.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_EQ(importError(file),
              file.string() + ": " + (dir.path() / "looks.mtl").string() + ": not a regular file (a FIFO)");
}

TEST(ImportObj, unknownMaterialsGetTheDefaultMaterialAndAWarningEachOnce) {
    const std::filesystem::path file = objData("unknown_material.obj");
    const ImportedModel model = import(file);
    const scene::Node& node = model.roots.at(0);
    ASSERT_EQ(node.geometry.size(), 2u);
    EXPECT_EQ(model.materials.at(node.geometry[0].material).name, "red");
    const scene::Material& fallback = model.materials.at(node.geometry[1].material);
    EXPECT_EQ(fallback.name, defaultModelMaterial().name);
    expectNear(fallback.kd, defaultModelMaterial().kd, 0.0);
    EXPECT_EQ(model.meshes.at(node.geometry[1].mesh).indices.size(), 9u) << "green, blue and green again";
    const std::string tail = "no .mtl file defines it; drawn with the default material";
    EXPECT_EQ(model.warnings, (std::vector<std::string>{file.string() + ": usemtl \"green\": " + tail,
                                                        file.string() + ": usemtl \"blue\": " + tail}));
}

TEST(ImportObj, usemtlWithoutAMaterialLibraryIsTheDefaultMaterial) {
    const std::filesystem::path file = objData("no_mtllib.obj");
    const ImportedModel model = import(file);
    ASSERT_EQ(model.materials.size(), 1u);
    EXPECT_EQ(model.materials[0].name, defaultModelMaterial().name);
    EXPECT_EQ(model.warnings.size(), 1u);
    EXPECT_EQ(model.files, Files{file});
}

TEST(ImportObj, trianglesAreCountedAgainstTheBudgetBeforeTheFacesAreBuilt) {
    const std::filesystem::path file = objData("two_materials.obj");  // 6 triangles
    EXPECT_EQ(import(file, scene::Limits{.meshTriangles = 6}).triangleCount, 6u);
    EXPECT_EQ(importError(file, scene::Limits{.meshTriangles = 5}),
              file.string() + ": at most 5 triangles per model file are supported, got 6");
    EXPECT_EQ(import(file, scene::Limits{.sceneTriangles = 11}, 5).triangleCount, 6u);
    EXPECT_EQ(importError(file, scene::Limits{.sceneTriangles = 10}, 5),
              file.string() + ": at most 10 triangles in all meshes are supported, got 11 with this one");
}

TEST(ImportObj, sharedCornersShareVertices) {
    const test::TempDir dir;
    constexpr int n = 20;  // n x n quads of a grid: (n + 1)^2 distinct corners
    std::ostringstream text;
    for (int y = 0; y <= n; ++y) {
        for (int x = 0; x <= n; ++x) text << "v " << x << ' ' << y << " 0\n";
    }
    for (int y = 0; y < n; ++y) {
        for (int x = 0; x < n; ++x) {
            const int a = y * (n + 1) + x + 1;
            text << "f " << a << ' ' << a + 1 << ' ' << a + n + 2 << ' ' << a + n + 1 << '\n';
        }
    }
    const ImportedModel model = import(dir.write("grid.obj", text.str()));
    const scene::Mesh& mesh = onlyMesh(model);
    EXPECT_EQ(mesh.vertices.size(), std::size_t((n + 1) * (n + 1)));
    EXPECT_EQ(mesh.indices.size(), std::size_t(6 * n * n));
}

TEST(LoadObj, allGroupsAreOneTwoSidedMeshWithoutReadingTheMaterials) {
    const scene::Mesh mesh = loadObj(objData("two_materials.obj"));
    EXPECT_EQ(mesh.indices.size(), 18u);
    EXPECT_TRUE(mesh.twoSided);
    EXPECT_EQ(loadObj(objData("missing_mtl.obj")).indices.size(), 3u) << "mtllib is not read";
}

TEST(LoadObj, repairsAreReportedToACallerThatAsks) {
    std::vector<std::string> warnings;
    (void)loadObj(objData("degenerate.obj"), scene::kMaxObjTriangles, &warnings);
    EXPECT_EQ(warnings, std::vector<std::string>{objData("degenerate.obj").string() + ": " + kDropped});
}

TEST(LoadObj, aScenesObjMeshRepairsAreItsLoadWarnings) {
    const std::string json = R"({"format": "vkphong-scene/1",
      "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]}, "materials": {"m": {"kd": [1, 1, 1]}},
      "root": {"geometry": [{"mesh": {"obj": ")" + objData("zero_normals.obj").string() + R"("}, "material": "m"}]}})";
    const scene::Scene s = scenefile::parseScene(json, "x.json");
    EXPECT_EQ(s.loadWarnings, std::vector<std::string>{"x.json: root.geometry[0].mesh.obj: " +
                                                       objData("zero_normals.obj").string() + ": " + kRepaired});
}

// A star of m points, corners alternately at radius R and r, pi / m apart: m triangles
// (centre, outer, inner) and m (centre, inner, outer), each R r sin(pi / m) / 2.
TEST(ImportObj, aStarPolygonIsEarClippedIntoNMinusTwoTrianglesOfItsArea) {
    constexpr int m = 12;
    constexpr double R = 2.0, r = 0.5;
    std::ostringstream text;
    text.precision(17);
    for (int k = 0; k < 2 * m; ++k) {
        const double a = k * std::numbers::pi / m, radius = k % 2 ? r : R;
        text << "v " << radius * std::cos(a) << ' ' << 7.0 << ' ' << -radius * std::sin(a) << '\n';  // the plane y = 7
    }
    text << 'f';
    for (int k = 1; k <= 2 * m; ++k) text << ' ' << k;
    const test::TempDir dir;
    const ImportedModel model = import(dir.write("star.obj", text.str() + "\n"));
    const std::vector<Triangle> t = triangles(onlyMesh(model));
    ASSERT_EQ(t.size(), std::size_t(2 * m - 2));
    double area = 0.0;
    for (const Triangle& tri : t) {
        const glm::dvec3 n = doubledArea(tri);
        EXPECT_GT(n.y, 0.0) << "counter-clockwise seen from +y, as the polygon";
        area += glm::length(n) / 2.0;
    }
    EXPECT_NEAR(area, m * R * r * std::sin(std::numbers::pi / m), 1e-5);
}

TEST(ImportObj, anObjInASceneBringsItsMaterialsNamedForTheFile) {
    const std::string json = R"({"format": "vkphong-scene/1",
      "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]},
      "root": {"children": [{"import": ")" + objData("unknown_material.obj").string() + R"("}]}})";
    const scene::Scene s = scenefile::parseScene(json, "x.json");
    std::vector<std::string> names;
    for (const scene::Material& m : s.materials) names.push_back(m.name);
    const std::string prefix = objData("unknown_material.obj").string() + ":";
    EXPECT_EQ(names, (std::vector<std::string>{prefix + "red", prefix + "default"}));
    EXPECT_EQ(s.inputFiles, (Files{objData("unknown_material.obj"), objData("two_materials.mtl")}));
    ASSERT_EQ(s.loadWarnings.size(), 2u);
    const std::string start = "x.json: root.children[0].import: " + objData("unknown_material.obj").string();
    EXPECT_EQ(s.loadWarnings[0].rfind(start, 0), 0u) << s.loadWarnings[0];
}

// The reader keeps the JSON paths (scenefile/node_paths.h): an OBJ's one node is named
// by its import, and as a glTF node's by a second import of the same file.
TEST(ImportObj, anImportedObjsNodeIsNamedByItsImportAndBySecondImportAsNodes0) {
    const std::string obj = objData("unknown_material.obj").string();
    const std::string json = R"({"format": "vkphong-scene/1",
      "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]},
      "root": {"children": [{"import": ")" + obj + R"("}, {"import": ")" + obj + R"("}]}})";
    scenefile::NodePaths paths;
    (void)scenefile::parseScene(json, "x.json", {}, &paths);
    EXPECT_EQ(paths.of({}).text(), "root");
    EXPECT_EQ(paths.of({0, 0}).text(), "root.children[0].import");
    EXPECT_EQ(paths.of({1, 0}).text(), "root.children[1].import.nodes[0]");
}

TEST(ImportObj, aTexturedObjGivenAloneIsASceneWithItsTexture) {
    const scene::Scene s = scenefile::sceneForModel(objData("textured.obj"));
    EXPECT_EQ(s.textures.size(), 1u);
    EXPECT_EQ(s.inputFiles.size(), 3u);
    EXPECT_EQ(s.root.children.at(0).name, "textured");
}

// Written by assimp from tests/data/gltf (README.md there): what an exporter writes,
// "g" groups, "f  1//1" with two spaces, a material library with unused materials.
TEST(ImportObj, assimpsExportOfTheCubeIsTwelveTrianglesWithItsFaceNormals) {
    const ImportedModel model = import(objData("cube_assimp.obj"));
    const scene::Mesh& mesh = onlyMesh(model);
    EXPECT_EQ(mesh.indices.size(), 36u);
    EXPECT_EQ(mesh.vertices.size(), 24u) << "8 corners, each in 3 faces of different normals";
    for (const Triangle& t : triangles(mesh)) {
        const glm::dvec3 flat = glm::normalize(doubledArea(t));
        for (const scene::Vertex& v : t) EXPECT_NEAR(std::abs(glm::dot(glm::dvec3(v.normal), flat)), 1.0, 1e-6);
    }
    const scene::Material& m = model.materials.at(model.roots.at(0).geometry.at(0).material);
    EXPECT_EQ(m.name, "DefaultMaterial");
    expectNear(m.kd, glm::vec3(0.6f), 1e-7);
    EXPECT_TRUE(model.warnings.empty());
}

TEST(ImportObj, assimpsExportOfTheHierarchyKeepsItsTwoMaterials) {
    const ImportedModel model = import(objData("hierarchy_assimp.obj"));
    const scene::Node& node = model.roots.at(0);
    ASSERT_EQ(node.geometry.size(), 2u);
    EXPECT_EQ(model.materials.at(node.geometry[0].material).name, "$Material_1");
    const scene::Material& gold = model.materials.at(node.geometry[1].material);
    EXPECT_EQ(gold.name, "Gold");
    expectNear(gold.kd, glm::vec3(1, 0.8, 0.2), 1e-7);
    expectNear(gold.ke, glm::vec3(0.1, 0.2, 0.3), 1e-7);
    EXPECT_FLOAT_EQ(gold.shininess, 250.0f);
    EXPECT_EQ(model.triangleCount, 2u);
}

}  // namespace
}  // namespace vkphong::import
