// What the instruments call a draw: its node's preorder index and path, its geometry's
// index in the node, its mesh and material names (scene/draw_names.h).
#include "scenefile/loader.h"
#include "scene/draw_names.h"

#include <gtest/gtest.h>

namespace vkphong::scene {
namespace {

Scene parse(const std::string& root) {
    return scenefile::parseScene(R"({"format": "vkphong-scene/1",
        "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]},
        "materials": {"red": {}, "blue": {}}, "root": )" + root + "}",
                                 "t.json");
}

// world -> (a: box, sphere), (unnamed -> (c: box)), in preorder world 0, a 1, #1 2, c 3.
constexpr const char* kTree = R"({"name": "world", "children": [
    {"name": "a", "geometry": [{"mesh": "box", "material": "red"}, {"mesh": "sphere", "material": "blue"}]},
    {"children": [{"name": "c", "geometry": [{"mesh": "box", "material": "blue"}]}]}]})";

TEST(DrawNames, nodePathsFollowThePreorderAndNameUnnamedNodesByChildIndex) {
    const Scene scene = parse(kTree);
    EXPECT_EQ(nodePaths(scene.root), (std::vector<std::string>{"world", "world/a", "world/#1", "world/#1/c"}));
}

TEST(DrawNames, eachDrawCarriesItsNodeAndGeometryIndex) {
    const Scene scene = parse(kTree);
    MatrixStack stack;
    const DrawList draws = traverse(scene, scene.parameterValues(), stack);
    ASSERT_EQ(draws.size(), 3u);
    EXPECT_EQ(draws[0].node, 1u);
    EXPECT_EQ(draws[0].geometry, 0u);
    EXPECT_EQ(draws[1].node, 1u);
    EXPECT_EQ(draws[1].geometry, 1u);
    EXPECT_EQ(draws[2].node, 3u);
    EXPECT_EQ(draws[2].geometry, 0u);
}

TEST(DrawNames, drawNamesNameNodeMeshAndMaterial) {
    const Scene scene = parse(kTree);
    MatrixStack stack;
    const DrawList draws = traverse(scene, scene.parameterValues(), stack);
    const std::vector<std::string> paths = nodePaths(scene.root);
    const DrawNames second = drawNames(scene, paths, draws[1]);
    EXPECT_EQ(second.node, "world/a");
    EXPECT_EQ(second.geometry, 1u);
    EXPECT_EQ(second.mesh, "sphere");
    EXPECT_EQ(second.material, "blue");
    EXPECT_EQ(drawNames(scene, paths, draws[2]).node, "world/#1/c");
}

}  // namespace
}  // namespace vkphong::scene
