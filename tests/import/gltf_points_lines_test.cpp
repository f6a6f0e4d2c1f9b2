// glTF's POINTS, LINES, LINE_LOOP and LINE_STRIP primitives as point and line meshes
// (issue 20, problem 6): make_features.py's points_and_lines.gltf, and the
// glTF-Asset-Generator's files of them in Debian's assimp-testmodels.
#include "scenefile/model_scene.h"

#include "gltf_data.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace vkphong::import {
namespace {

using test::corners;
using test::gltfData;
using Points = std::vector<glm::vec3>;

const glm::vec3 a(0, 0, 0), b(1, 0, 0), c(1, 1, 0), d(0, 1, 0);  // the file's corners 0 1 2 3

TEST(GltfPointsAndLines, aFileOfOnlyPointsAndLinesLoadsWithoutWarnings) {
    const scene::Scene s = scenefile::sceneForModel(gltfData("points_and_lines.gltf"));
    ASSERT_EQ(s.meshes.size(), 4u);
    EXPECT_EQ(s.root.children.at(0).geometry.size(), 4u);
    EXPECT_TRUE(s.loadWarnings.empty());
}

TEST(GltfPointsAndLines, pointsKeepTheirCornersAndTheFilesNormals) {
    const scene::Scene s = scenefile::sceneForModel(gltfData("points_and_lines.gltf"));
    const scene::Mesh& points = s.meshes.at(0);
    EXPECT_EQ(points.primitive, scene::Primitive::Points);
    EXPECT_EQ(corners(points), (Points{a, b, c, d}));
    EXPECT_EQ(test::normals(points), Points(4, glm::vec3(0, 0, 1)));
}

TEST(GltfPointsAndLines, linesPairTheCornersLoopsCloseAndStripsJoinEachToTheNext) {
    const scene::Scene s = scenefile::sceneForModel(gltfData("points_and_lines.gltf"));
    for (std::size_t m = 1; m < 4; ++m) EXPECT_EQ(s.meshes[m].primitive, scene::Primitive::Lines) << m;
    EXPECT_EQ(corners(s.meshes[1]), (Points{a, b, c, d}));                    // LINES: (0 1) (2 3)
    EXPECT_EQ(corners(s.meshes[2]), (Points{a, b, b, c, c, d, d, a}));        // LINE_LOOP
    EXPECT_EQ(corners(s.meshes[3]), (Points{a, b, b, c, c, d}));              // LINE_STRIP
    EXPECT_EQ(test::normals(s.meshes[3]), Points(4, glm::vec3(0.0f)));        // no NORMAL: 0
}

// Mesh_PrimitiveMode_00-03 draw without indices, 07-10 the same modes with them: 1024
// points, or 8 line ends (4 lines; the loop's 4 corners closed, the strip's 5 joined).
TEST(GltfPointsAndLines, theAssetGeneratorsPointAndLineModelsLoad) {
    const std::filesystem::path folder = "/usr/share/assimp/models/glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode";
    if (!std::filesystem::exists(folder)) GTEST_SKIP() << folder << " is absent (Debian's assimp-testmodels)";
    for (const char* n : {"00", "01", "02", "03", "07", "08", "09", "10"}) {
        const std::filesystem::path file = folder / ("Mesh_PrimitiveMode_" + std::string(n) + ".gltf");
        const scene::Scene s = scenefile::sceneForModel(file);
        ASSERT_EQ(s.meshes.size(), 1u) << file;
        const bool points = n == std::string("00") || n == std::string("07");
        EXPECT_EQ(s.meshes[0].primitive, points ? scene::Primitive::Points : scene::Primitive::Lines) << file;
        EXPECT_EQ(s.meshes[0].indices.size(), points ? 1024u : 8u) << file;
        EXPECT_TRUE(s.loadWarnings.empty()) << file;
    }
}

}  // namespace
}  // namespace vkphong::import
