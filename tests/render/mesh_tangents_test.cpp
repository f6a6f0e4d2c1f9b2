// Tangents made from a mesh's UVs (render/mesh_tangents.h), against glTF's convention:
// T along +u, B = cross(N, T) w up the image (uv's v runs down it). No device needed.
#include "material_scene.h"
#include "mesh_tangents.h"

#include <gtest/gtest.h>

namespace vkphong::test {
namespace {

TEST(MeshTangents, theSquaresTangentIsPlusXAndItsBitangentPlusY) {
    const scene::Mesh mesh = square();
    ASSERT_TRUE(render::lacksTangents(mesh));
    for (const scene::Vertex& v : render::withTangents(mesh, 0)) {
        EXPECT_NEAR(glm::distance(glm::vec3(v.tangent), glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
        EXPECT_EQ(v.tangent.w, 1.0f);
    }
}

TEST(MeshTangents, mirroredUvsTurnTheTangentAndTheSign) {
    scene::Mesh mesh = square();
    for (scene::Vertex& v : mesh.vertices) v.uv1 = {1.0f - v.uv.x, v.uv.y};  // u runs right to left
    for (const scene::Vertex& v : render::withTangents(mesh, 1)) {
        EXPECT_NEAR(glm::distance(glm::vec3(v.tangent), glm::vec3(-1, 0, 0)), 0.0f, 1e-6f);
        EXPECT_EQ(v.tangent.w, -1.0f) << "cross(N, T) is -y; the image's up is still +y";
    }
}

TEST(MeshTangents, noUvAreaLeavesNoTangentAndGivenTangentsAreKept) {
    scene::Mesh flat = square();
    for (scene::Vertex& v : flat.vertices) v.uv = glm::vec2(0.5f);
    for (const scene::Vertex& v : render::withTangents(flat, 0)) EXPECT_EQ(v.tangent, glm::vec4(0.0f));
    scene::Mesh given = square();
    given.vertices[0].tangent = {0, 1, 0, 1};
    EXPECT_FALSE(render::lacksTangents(given));
}

}  // namespace
}  // namespace vkphong::test
