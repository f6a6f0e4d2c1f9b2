// glTF accessors and primitives as meshes: byteStride, sparse accessors, normalized and
// plain integer components (KHR_mesh_quantization), strips and fans, files written by
// assimp (external .bin, .glb), and flat normals where a file has none. The hand-made
// files come from tests/data/gltf/make_features.py, with values known in closed form.
#include "scenefile/model_scene.h"

#include "gltf_data.h"
#include "test_util.h"

#include <gtest/gtest.h>

namespace vkphong::import {
namespace {

using test::corners;
using test::gltfData;
using test::normals;
using Points = std::vector<glm::vec3>;

TEST(GltfAccessors, interleavedAttributesAreReadByteStrideApart) {
    const scene::Scene s = scenefile::sceneForModel(gltfData("strided.gltf"));
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(corners(s.meshes[0]), (Points{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}}));
    EXPECT_EQ(normals(s.meshes[0]), Points(4, glm::vec3(0, 0, 1)));  // not the padding bytes
    EXPECT_EQ(s.meshes[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
}

TEST(GltfAccessors, sparseValuesReplaceTheirElementsAndFillAnAccessorWithoutBufferView) {
    const scene::Scene s = scenefile::sceneForModel(gltfData("sparse.gltf"));
    ASSERT_EQ(s.meshes.size(), 2u);
    // Flat normals: each triangle its own vertices, so corners are in triangle order.
    EXPECT_EQ(corners(s.meshes[0]), (Points{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}));
    EXPECT_EQ(corners(s.meshes[1]), (Points{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}}));
}

TEST(GltfAccessors, normalizedShortsAndBytesDecodeAsTheSpecificationSays) {
    const scene::Scene s = scenefile::sceneForModel(gltfData("quantized.gltf"));
    ASSERT_EQ(s.meshes.size(), 2u);
    // -32768 is -1, as -32767 is; 127 is 1.
    EXPECT_EQ(corners(s.meshes[0]), (Points{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, 1, 0}, {-1, 0, 0}}));
    EXPECT_EQ(normals(s.meshes[0]), Points(4, glm::vec3(0, 0, 1)));
    // Plain unsigned bytes are their values; the node's scale 0.5 brings them to size.
    EXPECT_EQ(corners(s.meshes[1]), (Points{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}}));
    EXPECT_EQ(s.root.children[1].transform.size(), 1u);
}

TEST(GltfAccessors, stripsAndFansBecomeTriangleListsWithTheSpecificationsWindings) {
    const scene::Scene s = scenefile::sceneForModel(gltfData("strips_and_fans.gltf"));
    ASSERT_EQ(s.meshes.size(), 5u);  // with the Wire's lines, points and triangles
    // Strip (0 1 2) (1 3 2); fan (1 2 0) (2 3 0) (3 4 0): all counter-clockwise from +z.
    EXPECT_EQ(corners(s.meshes[0]), (Points{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}));
    EXPECT_EQ(corners(s.meshes[1]), (Points{{1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, 0, 0},
                                            {-1, 0, 0}, {0, -1, 0}, {0, 0, 0}}));
    for (std::size_t m = 0; m < 2; ++m) EXPECT_EQ(normals(s.meshes[m]), Points(s.meshes[m].vertices.size(), glm::vec3(0, 0, 1)));
}

TEST(GltfAccessors, pointsAndLinesBesideTrianglesAreMeshesOfTheirOwnWithoutWarnings) {
    const scene::Scene s = scenefile::sceneForModel(gltfData("strips_and_fans.gltf"));
    const scene::Node& wire = s.root.children.at(2);
    ASSERT_EQ(wire.name, "wire");
    ASSERT_EQ(wire.geometry.size(), 3u);
    EXPECT_EQ(s.meshes.at(wire.geometry[0].mesh).primitive, scene::Primitive::Lines);
    EXPECT_EQ(corners(s.meshes.at(wire.geometry[0].mesh)), (Points{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}));
    EXPECT_EQ(s.meshes.at(wire.geometry[1].mesh).primitive, scene::Primitive::Points);
    EXPECT_EQ(s.meshes.at(wire.geometry[2].mesh).primitive, scene::Primitive::Triangles);
    EXPECT_TRUE(s.loadWarnings.empty());
}

TEST(GltfAccessors, assimpsGltfWithExternalBufferAndItsGlbGiveTheSameCube) {
    const scene::Scene gltf = scenefile::sceneForModel(gltfData("cube.gltf"));
    const scene::Scene glb = scenefile::sceneForModel(gltfData("cube.glb"));
    ASSERT_EQ(gltf.meshes.size(), 1u);
    ASSERT_EQ(glb.meshes.size(), 1u);
    EXPECT_EQ(gltf.meshes[0].indices.size(), 36u);
    EXPECT_EQ(corners(gltf.meshes[0]), corners(glb.meshes[0]));
    EXPECT_EQ(normals(gltf.meshes[0]), normals(glb.meshes[0]));
    for (const scene::Vertex& v : gltf.meshes[0].vertices) {
        EXPECT_EQ(glm::abs(v.position), glm::vec3(0.5f));
        EXPECT_FLOAT_EQ(glm::length(v.normal), 1.0f);
        // Each face's normal points out of the cube, along the position's largest axis.
        EXPECT_FLOAT_EQ(glm::dot(v.normal, v.position), 0.5f);
    }
    EXPECT_EQ(gltf.inputFiles, (std::vector<std::filesystem::path>{gltfData("cube.gltf"), gltfData("cube_0.bin")}));
    EXPECT_EQ(glb.inputFiles, std::vector<std::filesystem::path>{gltfData("cube.glb")});
}

TEST(GltfAccessors, aMeshWithoutNormalsGetsFlatOnes) {
    const scene::Scene s = scenefile::sceneForModel(gltfData("tetrahedron.glb"));  // assimp's, from an OBJ without normals
    ASSERT_EQ(s.meshes.size(), 1u);
    const scene::Mesh& m = s.meshes[0];
    ASSERT_EQ(m.indices.size(), 12u);
    for (std::size_t t = 0; t < 12; t += 3) {
        const glm::vec3 a = m.vertices[m.indices[t]].position, b = m.vertices[m.indices[t + 1]].position,
                        c = m.vertices[m.indices[t + 2]].position;
        const glm::vec3 face = glm::normalize(glm::cross(b - a, c - a));
        for (std::size_t k = 0; k < 3; ++k) test::expectNear(m.vertices[m.indices[t + k]].normal, face, 1e-6);
        EXPECT_GT(glm::dot(face, a + b + c), 0.0f);  // outward: the file's winding is kept
    }
}

}  // namespace
}  // namespace vkphong::import
