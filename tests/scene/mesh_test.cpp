// The built-in meshes: exact positions and normals, and counter-clockwise winding seen
// from outside (the cross product of a triangle's edges points along its normal).
#include "scene/mesh.h"

#include "test_util.h"

#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

namespace vkphong::scene {
namespace {

using test::expectNear;

struct Triangle {
    Vertex a, b, c;
    glm::vec3 cross() const { return glm::cross(b.position - a.position, c.position - a.position); }
    glm::vec3 centroid() const { return (a.position + b.position + c.position) / 3.0f; }
    glm::vec3 meanNormal() const { return a.normal + b.normal + c.normal; }
};

std::vector<Triangle> triangles(const Mesh& mesh) {
    EXPECT_EQ(mesh.indices.size() % 3, 0u);
    std::vector<Triangle> out;
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        for (std::size_t k = 0; k < 3; ++k) EXPECT_LT(mesh.indices[i + k], mesh.vertices.size());
        out.push_back({mesh.vertices.at(mesh.indices[i]), mesh.vertices.at(mesh.indices[i + 1]),
                       mesh.vertices.at(mesh.indices[i + 2])});
    }
    return out;
}

// Every triangle has area and winds counter-clockwise seen from where its normals point.
void expectCounterClockwiseFromOutside(const Mesh& mesh) {
    for (const Triangle& t : triangles(mesh)) {
        const glm::vec3 n = t.cross();
        ASSERT_GT(glm::length(n), 0.0f) << "degenerate triangle";
        EXPECT_GT(glm::dot(glm::normalize(n), glm::normalize(t.meanNormal())), 0.9f)
            << "triangle at " << t.centroid().x << ", " << t.centroid().y << ", " << t.centroid().z;
    }
}

void expectUnitNormals(const Mesh& mesh) {
    for (const Vertex& v : mesh.vertices) EXPECT_NEAR(glm::length(v.normal), 1.0, 1e-6);
}

TEST(Box, hasSixFlatFacesWithTheSixAxisNormals) {
    const Mesh box = makeBox();
    ASSERT_EQ(box.vertices.size(), 24u);
    ASSERT_EQ(box.indices.size(), 36u);
    std::map<std::tuple<float, float, float>, int> verticesPerNormal;
    for (const Vertex& v : box.vertices) ++verticesPerNormal[{v.normal.x, v.normal.y, v.normal.z}];
    const std::map<std::tuple<float, float, float>, int> expected{
        {{1, 0, 0}, 4}, {{-1, 0, 0}, 4}, {{0, 1, 0}, 4}, {{0, -1, 0}, 4}, {{0, 0, 1}, 4}, {{0, 0, -1}, 4}};
    EXPECT_EQ(verticesPerNormal, expected);
    EXPECT_FALSE(box.twoSided);
}

TEST(Box, isTheUnitCubeCentredAtTheOrigin) {
    const Mesh box = makeBox();
    for (const Vertex& v : box.vertices) {
        for (int i = 0; i < 3; ++i) EXPECT_EQ(std::abs(v.position[i]), 0.5f);
        EXPECT_EQ(glm::dot(v.position, v.normal), 0.5f) << "each vertex lies on its face's plane";
    }
}

TEST(Box, everyTriangleIsCounterClockwiseFromOutsideAndFlat) {
    const Mesh box = makeBox();
    expectCounterClockwiseFromOutside(box);
    for (const Triangle& t : triangles(box)) {
        EXPECT_TRUE(t.a.normal == t.b.normal && t.b.normal == t.c.normal);
        expectNear(glm::normalize(t.cross()), t.a.normal, 1e-6);
        EXPECT_NEAR(glm::length(t.cross()), 1.0, 1e-6) << "half of a unit square, doubled";
    }
}

TEST(Plane, isTheUnitSquareInXzFacingPlusYCounterClockwiseAndTwoSided) {
    const Mesh plane = makePlane();
    ASSERT_EQ(plane.vertices.size(), 4u);
    ASSERT_EQ(plane.indices.size(), 6u);
    EXPECT_TRUE(plane.twoSided);
    for (const Vertex& v : plane.vertices) {
        EXPECT_TRUE(v.normal == glm::vec3(0, 1, 0));
        EXPECT_EQ(v.position.y, 0.0f);
        EXPECT_EQ(std::abs(v.position.x), 0.5f);
        EXPECT_EQ(std::abs(v.position.z), 0.5f);
    }
    for (const Triangle& t : triangles(plane)) {
        EXPECT_GT(t.cross().y, 0.0f) << "counter-clockwise seen from +y";
        EXPECT_NEAR(glm::length(t.cross()), 1.0, 1e-6);
    }
}

TEST(Sphere, normalsAreUnitAndEqualPositionOverRadius) {
    const Mesh sphere = makeSphere();
    ASSERT_FALSE(sphere.vertices.empty());
    expectUnitNormals(sphere);
    for (const Vertex& v : sphere.vertices) expectNear(v.normal, v.position / 0.5f, 1e-6);
    EXPECT_FALSE(sphere.twoSided);
}

TEST(Sphere, everyTriangleIsCounterClockwiseFromOutside) {
    const Mesh sphere = makeSphere(12, 6);
    expectCounterClockwiseFromOutside(sphere);
    for (const Triangle& t : triangles(sphere)) EXPECT_GT(glm::dot(t.cross(), t.centroid()), 0.0f);
}

TEST(Sphere, hasOneRingPerStackAndNoPoleSlivers) {
    const int slices = 8, stacks = 4;
    const Mesh sphere = makeSphere(slices, stacks);
    EXPECT_EQ(sphere.vertices.size(), static_cast<std::size_t>((slices + 1) * (stacks + 1)));
    // Two triangles per quad except one at each pole per slice.
    EXPECT_EQ(sphere.indices.size(), static_cast<std::size_t>(3 * (2 * slices * stacks - 2 * slices)));
    EXPECT_THROW(makeSphere(2, 4), std::invalid_argument);
    EXPECT_THROW(makeSphere(8, 1), std::invalid_argument);
}

TEST(Cylinder, sideNormalsAreHorizontalUnitAndRadial) {
    const Mesh cylinder = makeCylinder(16);
    expectUnitNormals(cylinder);
    int side = 0, caps = 0;
    for (const Vertex& v : cylinder.vertices) {
        EXPECT_EQ(std::abs(v.position.y), 0.5f) << "height 1 centred on the origin";
        if (v.normal.y == 0.0f) {
            ++side;
            expectNear(glm::vec2(v.position.x, v.position.z), glm::vec2(v.normal.x, v.normal.z) * 0.5f, 1e-6);
        } else {
            ++caps;
            EXPECT_TRUE(v.normal == glm::vec3(0, v.position.y * 2.0f, 0)) << "flat caps face out";
            EXPECT_LE(glm::length(glm::vec2(v.position.x, v.position.z)), 0.5f + 1e-6f);
        }
    }
    EXPECT_GT(side, 0);
    EXPECT_GT(caps, 0);
}

TEST(Cylinder, everyTriangleIsCounterClockwiseFromOutside) {
    const Mesh cylinder = makeCylinder(10);
    expectCounterClockwiseFromOutside(cylinder);
    for (const Triangle& t : triangles(cylinder)) EXPECT_GT(glm::dot(t.cross(), t.centroid()), 0.0f);
    EXPECT_THROW(makeCylinder(2), std::invalid_argument);
}

TEST(BuiltinMesh, namesTheFourBuiltInsAndNothingElse) {
    EXPECT_EQ(builtinMesh("box")->vertices.size(), 24u);
    EXPECT_TRUE(builtinMesh("plane")->twoSided);
    EXPECT_EQ(builtinMesh("sphere")->vertices.size(), makeSphere().vertices.size());
    EXPECT_EQ(builtinMesh("cylinder")->vertices.size(), makeCylinder().vertices.size());
    EXPECT_FALSE(builtinMesh("cube").has_value());
    EXPECT_FALSE(builtinMesh("Box").has_value());
    EXPECT_FALSE(builtinMesh("").has_value());
}

}  // namespace
}  // namespace vkphong::scene
