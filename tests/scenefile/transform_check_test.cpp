// singularTransformWarnings: one message per transform that flattens the geometry
// below it, with its JSON path, at the parameter values given; none for thin, mirrored
// or ordinary transforms, nor where nothing is drawn.
#include "scenefile/loader.h"
#include "scenefile/transform_check.h"

#include <gtest/gtest.h>

namespace vkphong::scenefile {
namespace {

using Warnings = std::vector<std::string>;

scene::Scene parse(const std::string& root, NodePaths* paths = nullptr) {
    return parseScene(R"({"format": "vkphong-scene/1",
        "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]},
        "parameters": {"s": {"value": 1}, "ax": {"value": 1}},
        "materials": {"m": {}}, "root": )" + root + "}",
                      "t.json", {}, paths);
}

Warnings warningsOf(const std::string& root) {
    NodePaths paths;
    const scene::Scene scene = parse(root, &paths);
    return singularTransformWarnings(scene, paths, scene.parameterValues());
}

const std::string kBox = R"({"mesh": "box", "material": "m"})";

TEST(SingularTransforms, ordinaryThinAndMirroredTransformsGiveNoWarnings) {
    EXPECT_EQ(warningsOf(R"({"transform": [{"rotate": {"angle": 30, "axis": [1, 1, 0]}}, {"translate": [1, 2, 3]}],
        "geometry": [)" + kBox + R"(, {"mesh": "sphere", "material": "m",
                      "transform": [{"scale": [1, 0.001, 1]}, {"scale": [-1, 1, 1]}]}],
        "children": [{"transform": [{"matrix": [2, 0, 0, 0, 0, 0, 3, 0, 0, -1, 0, 0, 5, 5, 5, 1]}],
                      "geometry": [)" + kBox + "]}]}"),
              Warnings{});
}

TEST(SingularTransforms, aZeroScaleOnAnEdgeIsNamedOnceForAllTheGeometryBelowIt) {
    EXPECT_EQ(warningsOf(R"({"children": [{"geometry": [)" + kBox + R"(]},
        {"transform": [{"translate": [1, 0, 0]}, {"scale": [1, 0, 1]}, {"scale": [0, 1, 1]}],
         "geometry": [)" + kBox + "," + kBox + R"(], "children": [{"geometry": [)" + kBox + "]}]}]}"),
              Warnings{"t.json: root.children[1].transform[1].scale: singular transform (determinant 0): "
                       "geometry below is flat"});
}

// A model moved by 1e38 drew nothing and said nothing: a float's spacing there is 1e31.
TEST(SingularTransforms, geometryMovedPastWhatFloatsResolveIsNamedOncePerNode) {
    const std::string far = "its transform moves its geometry past the float range, or so far from the origin that float "
                            "positions cannot resolve it: it cannot be drawn";
    EXPECT_EQ(warningsOf(R"({"children": [{"name": "near", "transform": [{"translate": [1e6, 0, 0]}], "geometry": [)" + kBox +
                         R"(]}, {"name": "far", "transform": [{"translate": [1e38, 0, 0]}], "geometry": [)" + kBox + "," +
                         kBox + R"(]}, {"transform": [{"scale": [1e30, 1e30, 1e30]}], "children": [
                         {"transform": [{"scale": [1e9, 1, 1]}], "geometry": [)" + kBox + "]}]}]}"),
              (Warnings{"t.json: root.children[1] \"far\": " + far, "t.json: root.children[2].children[0]: " + far}));
}

TEST(SingularTransforms, aSingularEdgeAboveNoGeometryIsNotWarned) {
    EXPECT_EQ(warningsOf(R"({"children": [{"transform": [{"scale": [0, 0, 0]}], "children": [{}]}]})"), Warnings{});
}

TEST(SingularTransforms, aGeometrysOwnSingularOperationNamesThatGeometry) {
    EXPECT_EQ(warningsOf(R"({"geometry": [)" + kBox + R"(, {"mesh": "plane", "material": "m",
        "transform": [{"translate": [0, 1, 0]}, {"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0, 0, 1]}]}]})"),
              Warnings{"t.json: root.geometry[1].transform[1].matrix: singular transform (determinant 0): "
                       "this geometry is flat"});
}

TEST(SingularTransforms, eachSingularTransformIsNamedInFileOrderEvenBelowAnother) {
    EXPECT_EQ(warningsOf(R"({"transform": [{"scale": [0, 1, 1]}], "children": [
        {"transform": [{"scale": [1, 1, 0]}], "geometry": [)" + kBox + R"(]},
        {"geometry": [{"mesh": "box", "material": "m", "transform": [{"scale": [1, 0, 1]}]}]}]})"),
              (Warnings{"t.json: root.transform[0].scale: singular transform (determinant 0): geometry below is flat",
                        "t.json: root.children[0].transform[0].scale: singular transform (determinant 0): "
                        "geometry below is flat",
                        "t.json: root.children[1].geometry[0].transform[0].scale: singular transform (determinant 0): "
                        "this geometry is flat"}));
}

TEST(SingularTransforms, theParameterValuesGivenDecide) {
    NodePaths paths;
    const scene::Scene scene = parse(R"({"transform": [{"scale": ["s", 1, "-s"]}], "geometry": [)" + kBox + "]}", &paths);
    EXPECT_EQ(singularTransformWarnings(scene, paths, std::vector<float>{1, 1}), Warnings{});
    EXPECT_EQ(singularTransformWarnings(scene, paths, std::vector<float>{0, 1}),
              Warnings{"t.json: root.transform[0].scale: singular transform (determinant 0): geometry below is flat"});
}

TEST(SingularTransforms, columnsParallelToWithinAMillionthAreSingular) {
    // Columns (1, 0, 0) and (1, 1e-7, 0): det 1e-7 against column lengths of about 1.
    EXPECT_EQ(warningsOf(R"({"transform": [{"matrix": [1, 0, 0, 0, 1, 1e-7, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}],
        "geometry": [)" + kBox + "]}"),
              Warnings{"t.json: root.transform[0].matrix: singular transform (determinant 1e-07): geometry below is flat"});
    EXPECT_EQ(warningsOf(R"({"transform": [{"matrix": [1, 0, 0, 0, 1, 1e-5, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}],
        "geometry": [)" + kBox + "]}"),
              Warnings{});
}

TEST(SingularTransforms, aFlatProductOfNonSingularOperationsNamesTheGeometry) {
    // Each shear alone has det 2^-10 for columns of length about 1; the two make 2^-20.
    const std::string shear = R"({"matrix": [1, 0, 0, 0, 1, 0.0009765625, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]})";
    EXPECT_EQ(warningsOf(R"({"transform": [)" + shear + R"(], "geometry": [{"mesh": "box", "material": "m",
        "transform": [)" + shear + "]}]}"),
              Warnings{"t.json: root.geometry[0]: singular model matrix (determinant 9.536743e-07): this geometry is flat"});
}

TEST(SingularTransforms, aSceneTraversalRefusesGivesNoWarnings) {
    NodePaths paths;
    const scene::Scene scene = parse(R"({"transform": [{"rotate": {"angle": 10, "axis": ["ax", 0, 0]}}, {"scale": [0, 1, 1]}],
        "geometry": [)" + kBox + "]}", &paths);
    EXPECT_EQ(singularTransformWarnings(scene, paths, std::vector<float>{1, 0}), Warnings{});
}

TEST(IsSingular, comparesTheDeterminantWithTheColumnLengths) {
    EXPECT_FALSE(isSingular(glm::mat4(1.0f)));
    EXPECT_FALSE(isSingular(glm::mat4(1e-3f)));  // small but a true volume
    EXPECT_TRUE(isSingular(glm::mat4(0.0f)));
    glm::mat4 m(1.0f);
    m[2] = glm::vec4(m[0].x, m[0].y, m[0].z, 0) * 3.0f;  // the third column along the first
    EXPECT_TRUE(isSingular(m));
}

}  // namespace
}  // namespace vkphong::scenefile
