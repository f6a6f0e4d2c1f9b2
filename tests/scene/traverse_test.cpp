// Traversal with the matrix stack: the robot arm's draws against closed forms, what is
// and is not inherited, the stack left as found, normal matrices and mirroring.
#include "scenefile/loader.h"
#include "scene/traverse.h"

#include "test_util.h"

#include <cstring>
#include <stdexcept>

namespace vkphong::scene {
namespace {

using test::expectNear;
using test::rad;
using test::Rx;
using test::Ry;
using test::Rz;
using test::S;
using test::T;

// The lecture's robot arm: base turned by theta about y; the upper arm at height h1
// turned by phi about z; the lower arm at h2 along the upper arm turned by psi. Each
// box is scaled to its part's length and lifted so that it starts at its joint.
constexpr const char* kRobotArm = R"({
  "format": "vkphong-scene/1",
  "camera": { "eye": [6, 5, 9], "center": [0, 2, 0], "up": [0, 1, 0] },
  "parameters": { "theta": { "value": 30 }, "phi": { "value": 45 }, "psi": { "value": -60 },
                  "h1": { "value": 1.5 }, "h2": { "value": 2 }, "h3": { "value": 1.25 } },
  "materials": { "grey": { "kd": [0.5, 0.5, 0.5] }, "red": { "kd": [0.8, 0.2, 0.2] },
                 "blue": { "kd": [0.2, 0.2, 0.8] } },
  "root": {
    "name": "base",
    "transform": [ { "rotate": { "angle": "theta", "axis": [0, 1, 0] } } ],
    "geometry": [ { "mesh": "cylinder", "material": "grey",
                    "transform": [ { "translate": [0, 0.75, 0] }, { "scale": [2, "h1", 2] } ] } ],
    "children": [ {
      "name": "upper_arm",
      "transform": [ { "translate": [0, "h1", 0] }, { "rotate": { "angle": "phi", "axis": [0, 0, 1] } } ],
      "geometry": [ { "mesh": "box", "material": "red",
                      "transform": [ { "translate": [0, 1, 0] }, { "scale": [0.4, "h2", 0.4] } ] } ],
      "children": [ {
        "name": "lower_arm",
        "transform": [ { "translate": [0, "h2", 0] }, { "rotate": { "angle": "psi", "axis": [0, 0, 1] } } ],
        "geometry": [ { "mesh": "box", "material": "blue",
                        "transform": [ { "translate": [0, 0.625, 0] }, { "scale": [0.3, "h3", 0.3] } ] } ]
      } ]
    } ]
  }
})";

struct Pose {
    double theta, phi, psi;
};
constexpr double h1 = 1.5, h2 = 2.0, h3 = 1.25;
constexpr Pose kPoses[] = {{30, 45, -60}, {0, 0, 0}, {-120, 90, 90}, {200, -33, 17.5}};

std::vector<float> values(const Pose& p) {  // in the file's parameter order
    return {static_cast<float>(p.theta), static_cast<float>(p.phi), static_cast<float>(p.psi),
            static_cast<float>(h1),      static_cast<float>(h2),    static_cast<float>(h3)};
}

DrawList traverseFresh(const Scene& scene, std::span<const float> parameters) {
    MatrixStack stack;
    return traverse(scene, parameters, stack);
}

Scene parse(const std::string& root, const std::string& parameters = "{}") {
    return scenefile::parseScene(R"({"format": "vkphong-scene/1",
        "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]},
        "parameters": )" + parameters +
                          R"(, "materials": {"m0": {}, "m1": {}, "m2": {}, "m3": {}, "m4": {}}, "root": )" + root + "}",
                      "t.json");
}

TEST(Traverse, robotArmThreeDrawsHaveTheClosedFormMatrices) {
    const Scene scene = scenefile::parseScene(kRobotArm, "robot.json");
    for (const Pose& p : kPoses) {
        SCOPED_TRACE(testing::Message() << "theta " << p.theta << " phi " << p.phi << " psi " << p.psi);
        const DrawList draws = traverseFresh(scene, values(p));
        ASSERT_EQ(draws.size(), 3u);
        const glm::dmat4 base = Ry(p.theta);
        const glm::dmat4 upper = base * T(0, h1, 0) * Rz(p.phi);
        const glm::dmat4 lower = upper * T(0, h2, 0) * Rz(p.psi);
        const glm::dmat4 expected[] = {base * T(0, 0.75, 0) * S(2, h1, 2), upper * T(0, 1, 0) * S(0.4, h2, 0.4),
                                       lower * T(0, 0.625, 0) * S(0.3, h3, 0.3)};
        for (std::size_t i = 0; i < 3; ++i) {
            expectNear(draws[i].model, expected[i], 1e-5);
            expectNear(draws[i].normal, glm::inverse(glm::transpose(glm::dmat3(expected[i]))), 1e-5);
            EXPECT_FALSE(draws[i].mirrored);
            EXPECT_EQ(draws[i].material, i);
        }
        EXPECT_EQ(draws[0].mesh, 0u);  // cylinder, first used
        EXPECT_EQ(draws[1].mesh, 1u);  // box
        EXPECT_EQ(draws[2].mesh, 1u);  // the same box
    }
}

TEST(Traverse, robotArmLowerBoxTopIsTheForwardKinematicsTip) {
    const Scene scene = scenefile::parseScene(kRobotArm, "robot.json");
    for (const Pose& p : kPoses) {
        const DrawList draws = traverseFresh(scene, values(p));
        const double x = -h2 * std::sin(rad(p.phi)) - h3 * std::sin(rad(p.phi + p.psi));
        const double y = h1 + h2 * std::cos(rad(p.phi)) + h3 * std::cos(rad(p.phi + p.psi));
        const glm::dvec3 tip(std::cos(rad(p.theta)) * x, y, -std::sin(rad(p.theta)) * x);
        expectNear(glm::vec3(draws.at(2).model * glm::vec4(0, 0.5f, 0, 1)), tip, 1e-5);
    }
}

TEST(Traverse, usesTheGivenParameterValuesNotTheStoredOnes) {
    Scene scene = scenefile::parseScene(kRobotArm, "robot.json");
    const std::vector<float> stored = scene.parameterValues();
    const Pose other{10, 20, 30};
    expectNear(traverseFresh(scene, values(other)).at(0).model, Ry(10) * T(0, 0.75, 0) * S(2, h1, 2), 1e-5);
    expectNear(traverseFresh(scene, stored).at(0).model, Ry(30) * T(0, 0.75, 0) * S(2, h1, 2), 1e-5);
    scenefile::setParameter(scene, "theta", -45.0f);
    expectNear(traverseFresh(scene, scene.parameterValues()).at(0).model, Ry(-45) * T(0, 0.75, 0) * S(2, h1, 2), 1e-5);
}

TEST(Traverse, geometryTransformIsNotInheritedByChildren) {
    const Scene scene = parse(R"({
        "transform": [{"translate": [0, 1, 0]}],
        "geometry": [{"mesh": "box", "material": "m0",
                      "transform": [{"translate": [5, 0, 0]}, {"scale": [3, 3, 3]}]}],
        "children": [{"transform": [{"rotate": {"angle": 90, "axis": [1, 0, 0]}}],
                      "geometry": [{"mesh": "box", "material": "m1"}]}]})");
    const DrawList draws = traverseFresh(scene, scene.parameterValues());
    ASSERT_EQ(draws.size(), 2u);
    expectNear(draws[0].model, T(0, 1, 0) * T(5, 0, 0) * S(3, 3, 3), 1e-6);
    expectNear(draws[1].model, T(0, 1, 0) * Rx(90), 1e-6);
}

TEST(Traverse, leavesTheStackAsItFoundItAndStartsFromItsTop) {
    const Scene scene = scenefile::parseScene(kRobotArm, "robot.json");
    MatrixStack stack;
    stack.translate({1, 2, 3});
    stack.push();
    stack.rotate(20.0f, {1, 1, 1});
    const glm::mat4 before = stack.top();
    const DrawList draws = traverse(scene, scene.parameterValues(), stack);
    EXPECT_EQ(stack.depth(), 2u);
    EXPECT_EQ(std::memcmp(&stack.top(), &before, sizeof before), 0);
    expectNear(draws.at(0).model, glm::dmat4(before) * Ry(30) * T(0, 0.75, 0) * S(2, h1, 2), 1e-5);
}

TEST(Traverse, emitsDrawsDepthFirstWithEachNodesGeometryBeforeItsChildren) {
    const Scene scene = parse(R"({
        "geometry": [{"mesh": "box", "material": "m0"}],
        "children": [
          {"geometry": [{"mesh": "box", "material": "m1"}, {"mesh": "sphere", "material": "m2"}],
           "children": [{"geometry": [{"mesh": "box", "material": "m3"}]}]},
          {"geometry": [{"mesh": "plane", "material": "m4"}]}]})");
    const DrawList draws = traverseFresh(scene, scene.parameterValues());
    ASSERT_EQ(draws.size(), 5u);
    for (std::uint32_t i = 0; i < 5; ++i) EXPECT_EQ(draws[i].material, i);
    EXPECT_EQ(draws[2].mesh, 1u);
    EXPECT_EQ(draws[4].mesh, 2u);
}

TEST(NormalMatrix, ofScale123IsDiagonalOneHalfThird) {
    const glm::mat3 n = normalMatrix(glm::mat4(S(1, 2, 3)));
    expectNear(n, glm::dmat3(test::rows(1, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1.0 / 3, 0, 0, 0, 0, 1)), 1e-7);
    const Scene scene =
        parse(R"({"geometry": [{"mesh": "box", "material": "m0", "transform": [{"scale": [1, 2, 3]}]}]})");
    expectNear(traverseFresh(scene, {}).at(0).normal, n, 0.0);
}

TEST(NormalMatrix, keepsTransformedNormalsPerpendicularToTransformedTangents) {
    const glm::mat4 scale(S(1, 2, 3));
    const glm::mat4 mixed(Rz(30) * T(4, 5, 6) * S(1, 2, 3) * Rx(40) * S(0.5, 1, 4));
    for (const glm::mat4& model : {scale, mixed}) {
        const glm::mat3 n = normalMatrix(model);
        for (const auto& [normal, tangent] : {std::pair{glm::vec3(1, 1, 0), glm::vec3(1, -1, 0)},
                                              std::pair{glm::vec3(0.3f, -0.2f, 0.9f), glm::vec3(0.9f, 0, -0.3f)}}) {
            ASSERT_NEAR(glm::dot(normal, tangent), 0.0, 1e-7);
            const glm::vec3 m = n * normal, t = glm::mat3(model) * tangent;
            EXPECT_NEAR(glm::dot(glm::normalize(m), glm::normalize(t)), 0.0, 1e-6);
        }
    }
}

TEST(NormalMatrix, ofASingularScaleStillMapsTheSurvivingFaceNormal) {
    expectNear(normalMatrix(glm::mat4(S(1, 0, 1))), glm::dmat3(S(0, 1, 0)), 0.0);
}

TEST(Traverse, negativeDeterminantIsMirrored) {
    const Scene scene = parse(R"({"geometry": [
        {"mesh": "box", "material": "m0", "transform": [{"scale": [-1, 1, 1]}]},
        {"mesh": "box", "material": "m0", "transform": [{"scale": [-1, -1, 1]}]},
        {"mesh": "box", "material": "m0", "transform": [{"rotate": {"angle": 180, "axis": [0, 1, 0]}}]},
        {"mesh": "box", "material": "m0", "transform": [{"scale": [1, 1, "s"]}]}]})",
                              R"({"s": {"value": -2}})");
    const DrawList draws = traverseFresh(scene, scene.parameterValues());
    ASSERT_EQ(draws.size(), 4u);
    EXPECT_TRUE(draws[0].mirrored);
    EXPECT_FALSE(draws[1].mirrored) << "two reflections make a rotation";
    EXPECT_FALSE(draws[2].mirrored);
    EXPECT_TRUE(draws[3].mirrored);
    expectNear(draws[0].normal, glm::dmat3(S(-1, 1, 1)), 0.0);
}

TEST(Traverse, zeroAxisFromParametersThrowsAndRestoresTheStack) {
    const Scene scene = parse(R"({"children": [{"name": "joint",
        "transform": [{"rotate": {"angle": 30, "axis": ["a", "b", 0]}}]}]})",
                              R"({"a": {"value": 0}, "b": {"value": 1}})");
    MatrixStack stack;
    stack.translate({1, 0, 0});
    const glm::mat4 before = stack.top();
    EXPECT_NO_THROW(traverse(scene, scene.parameterValues(), stack));
    const std::vector<float> zero{0.0f, 0.0f};
    try {
        (void)traverse(scene, zero, stack);
        FAIL() << "a zero axis was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), "node \"joint\": rotation axis must not be zero");
    }
    EXPECT_EQ(stack.depth(), 1u);
    EXPECT_TRUE(stack.top() == before);
}

TEST(Resolve, readsLiteralsParametersAndNegatedParameters) {
    const std::vector<float> p{2.5f, -4.0f};
    EXPECT_EQ(resolve(Value{7.0f, std::nullopt, false}, p), 7.0f);
    EXPECT_EQ(resolve(Value{0.0f, 0u, false}, p), 2.5f);
    EXPECT_EQ(resolve(Value{0.0f, 1u, true}, p), 4.0f);
    EXPECT_THROW((void)resolve(Value{0.0f, 2u, false}, p), std::out_of_range);
}

TEST(Apply, matrixOpIsColumnMajorAndOpsConcatenateOnTheRight) {
    const Scene scene = parse(R"({"transform": [
        {"matrix": [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  "-tx", 5, 6, 1]},
        {"scale": [2, 2, 2]}]})",
                              R"({"tx": {"value": 4}})");
    MatrixStack stack;
    apply(scene.root.transform, scene.parameterValues(), stack);
    expectNear(stack.top(), T(-4, 5, 6) * S(2, 2, 2), 0.0);
    EXPECT_EQ(stack.depth(), 1u) << "apply pushes nothing";
}

}  // namespace
}  // namespace vkphong::scene
