// Wavefront OBJ loading as a scene's mesh: triangulation, flat normals where the
// file has none, normals from the file where it has them, errors naming the file.
#include "import/obj/obj.h"

#include "test_util.h"

#include <chrono>
#include <future>
#include <memory>
#include <stdexcept>
#include <sys/stat.h>
#include <thread>

namespace vkphong::import {
namespace {

using test::expectNear;

std::string errorOf(const std::filesystem::path& file, std::size_t maxTriangles = scene::kMaxObjTriangles) {
    try {
        (void)loadObj(file, maxTriangles);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(LoadObj, quadWithoutNormalsIsTriangulatedWithFlatCounterClockwiseNormals) {
    const test::TempDir dir;
    // A unit quad in the xy plane, counter-clockwise seen from +z.
    const auto file = dir.write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
    const scene::Mesh mesh = loadObj(file);
    ASSERT_EQ(mesh.indices.size(), 6u);
    for (const scene::Vertex& v : mesh.vertices) EXPECT_TRUE(v.normal == glm::vec3(0, 0, 1));
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
        const glm::vec3 a = mesh.vertices[mesh.indices[i]].position;
        const glm::vec3 b = mesh.vertices[mesh.indices[i + 1]].position;
        const glm::vec3 c = mesh.vertices[mesh.indices[i + 2]].position;
        expectNear(glm::cross(b - a, c - a), glm::vec3(0, 0, 1), 1e-6);
    }
    EXPECT_TRUE(mesh.twoSided) << "OBJ faces are drawn from both sides";
}

TEST(LoadObj, fileNormalsAreNormalisedAndSharedCornersShareVertices) {
    const test::TempDir dir;
    const auto file = dir.write("tris.obj",
                                "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                "vn 0 0 2\nvn 0 3 4\n"
                                "f 1//1 2//1 3//2\nf 2//1 4//1 3//2\n");
    const scene::Mesh mesh = loadObj(file);
    ASSERT_EQ(mesh.indices.size(), 6u);
    EXPECT_EQ(mesh.vertices.size(), 4u) << "(position, normal) pairs 1/1 2/1 3/2 4/1";
    expectNear(mesh.vertices[mesh.indices[0]].normal, glm::vec3(0, 0, 1), 1e-6);
    expectNear(mesh.vertices[mesh.indices[2]].normal, glm::vec3(0, 0.6f, 0.8f), 1e-6);
    EXPECT_EQ(mesh.indices[2], mesh.indices[5]);
}

TEST(LoadObj, negativeIndicesCountFromTheEnd) {
    const test::TempDir dir;
    const auto file = dir.write("neg.obj", "v 0 0 0\nv 0 0 -1\nv 0 1 0\nf -3 -2 -1\n");
    const scene::Mesh mesh = loadObj(file);
    ASSERT_EQ(mesh.vertices.size(), 3u);
    expectNear(mesh.vertices[0].normal, glm::vec3(1, 0, 0), 1e-6);
}

TEST(LoadObj, shippedTetrahedronHasFourOutwardFlatFaces) {
    const scene::Mesh mesh = loadObj(std::filesystem::path(VKPHONG_ASSETS_DIR) / "meshes/tetrahedron.obj");
    ASSERT_EQ(mesh.indices.size(), 12u);
    EXPECT_EQ(mesh.vertices.size(), 12u) << "flat normals: one vertex per face corner";
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
        const scene::Vertex& a = mesh.vertices[mesh.indices[i]];
        const glm::vec3 centroid =
            (a.position + mesh.vertices[mesh.indices[i + 1]].position + mesh.vertices[mesh.indices[i + 2]].position) / 3.0f;
        EXPECT_NEAR(glm::dot(a.normal, glm::normalize(centroid)), 1.0, 1e-6) << "face " << i / 3;
    }
}

TEST(LoadObj, missingFileThrowsRuntimeErrorNamingTheFile) {
    const test::TempDir dir;
    const std::string message = errorOf(dir.path() / "nope.obj");
    EXPECT_NE(message.find("nope.obj"), std::string::npos) << message;
}

TEST(LoadObj, fileWithoutFacesThrowsNamingTheFile) {
    const test::TempDir dir;
    const auto file = dir.write("points.obj", "v 0 0 0\nv 1 0 0\n");
    const std::string message = errorOf(file);
    EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
}

TEST(LoadObj, outOfRangeIndexThrowsNamingTheFile) {
    const test::TempDir dir;
    const auto file = dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
    const std::string message = errorOf(file);
    EXPECT_NE(message.find("bad.obj"), std::string::npos) << message;
}

// tinyobjloader (the reader before vkphong's own) read "nan" and "inf" as 0 and wrapped
// indices past INT_MAX (atoi): each is refused at its line, as an index past its list is (docs/scene_format.md, "Indices").
TEST(LoadObj, numbersTinyobjloaderWouldReadOtherwiseAreRefusedAtTheirLine) {
    const test::TempDir dir;
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    const auto refused = [&](const std::string& name, const std::string& text) {
        return errorOf(dir.write(name, text));
    };
    const std::string at = (dir.path() / "x.obj").string();
    EXPECT_EQ(refused("x.obj", "v nan 1 0\n" + tri + "f 2 3 4\n"), at + ":1: \"nan\" is not a number");
    EXPECT_EQ(refused("x.obj", tri + "v inf 1 0\nf 1 2 3\n"), at + ":4: \"inf\" is not a number");
    EXPECT_EQ(refused("x.obj", tri + "vn 0 -nan 1\nf 1//1 2//1 3//1\n"), at + ":4: \"-nan\" is not a number");
    EXPECT_EQ(refused("x.obj", tri + "vt 0 INF\nf 1/1 2/1 3/1\n"), at + ":4: \"INF\" is not a number");
    EXPECT_EQ(refused("x.obj", "v 1e39 1 0\n" + tri + "f 2 3 4\n"),
              at + ":1: \"1e39\" is out of range (a float's largest is 3.4e38)");
    EXPECT_EQ(refused("x.obj", tri + "f 1 2 99999999999999999999\n"),
              at + ":4: vertex index \"99999999999999999999\" out of range (3 vertices in the file)");
    EXPECT_EQ(refused("x.obj", tri + "f 1 2 2147483648\n"),
              at + ":4: vertex index \"2147483648\" out of range (3 vertices in the file)");
    EXPECT_EQ(refused("x.obj", tri + "f 1 2 -4\n"), at + ":4: vertex index \"-4\" out of range (3 vertices above the line)");
    EXPECT_EQ(refused("x.obj", tri + "vt 0 0\nf 1/1 2/2 3/1\n"),
              at + ":5: texture coordinate index \"2\" out of range (1 texture coordinates in the file)");
    EXPECT_EQ(refused("x.obj", tri + "f 1 2 3x\n"), at + ":4: vertex index \"3x\" is not an integer");
    const std::string longText(200, '7');
    EXPECT_EQ(refused("x.obj", tri + "f 1 2 " + longText + "\n"),
              at + ":4: vertex index \"" + longText.substr(0, 80) + "\"... out of range (3 vertices in the file)");
    // What tinyobjloader reads as written still loads: an underflow, '+', ".5", a comment.
    EXPECT_EQ(loadObj(dir.write("ok.obj", "v 1e-400 0 0 # a\nv +1 0 0\nv .5 1 0\nvn 0 0 1\nf 1//1 2//1 3//-1\n"))
                  .indices.size(),
              3u);
}

// One mesh is one primitive: a scene's obj mesh keeps the faces and says what it left out.
TEST(LoadObj, linesAndPointsAreLeftOutOfASceneMeshWithAWarning) {
    const test::TempDir dir;
    const auto file = dir.write("mixed.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nl 1 2 3\np 1 2\n");
    std::vector<std::string> warnings;
    EXPECT_EQ(loadObj(file, scene::kMaxObjTriangles, &warnings).indices.size(), 3u);
    EXPECT_EQ(warnings, std::vector<std::string>{file.string() + ": 2 l and p lines are not drawn in a scene's obj mesh "
                                                                 "(faces only; \"import\" the file to draw them)"});
    const auto lines = dir.write("lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n");
    EXPECT_EQ(errorOf(lines), lines.string() + ": the OBJ file has no faces (a scene's obj mesh draws faces only)");
}

TEST(LoadObj, onlyRegularFilesAreReadAndTheOthersAreNamedByKind) {
    test::expectOnlyRegularFilesRead("pipe.obj", [](const std::filesystem::path& file) { return errorOf(file); });
}

TEST(LoadObj, trianglesOverTheLimitAreRefusedBeforeTheMeshIsBuilt) {
    const test::TempDir dir;
    const auto file = dir.write("quads.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nf 4 3 2 1\n");
    EXPECT_EQ(loadObj(file, 4).indices.size(), 12u);
    EXPECT_EQ(errorOf(file, 3), file.string() + ": at most 3 triangles per mesh are supported, got 4");
    EXPECT_EQ(scene::kMaxObjTriangles, 4'000'000u);
}

// vkphong's materials come from the scene, so a material library is never opened: a
// FIFO named by mtllib (which nothing writes to) would otherwise block the load.
TEST(LoadObj, materialLibrariesAreNotOpened) {
    const test::TempDir dir;
    ASSERT_EQ(::mkfifo((dir.path() / "looks.mtl").c_str(), 0600), 0);
    const auto file = dir.write("tri.obj", "mtllib looks.mtl\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    auto loaded = std::make_shared<std::promise<std::size_t>>();
    std::future<std::size_t> indices = loaded->get_future();
    std::thread([loaded, file] {  // detached: if the load blocks, the test still ends
        try {
            loaded->set_value(loadObj(file).indices.size());
        } catch (...) {
            loaded->set_exception(std::current_exception());
        }
    }).detach();
    ASSERT_EQ(indices.wait_for(std::chrono::seconds(10)), std::future_status::ready) << "blocked opening looks.mtl";
    EXPECT_EQ(indices.get(), 3u);
}

}  // namespace
}  // namespace vkphong::import
