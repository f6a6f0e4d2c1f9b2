// Damaged model files: each of 200 random byte changes to a valid GLB (its
// header, JSON and binary chunk) and .gltf either imports or is refused with a
// SceneError naming the file; no other exception, crash or hang (the asan preset also
// catches reads out of bounds). Deterministic: a fixed seed.
#include "scenefile/loader.h"
#include "scenefile/model_scene.h"

#include "io/input_file.h"

#include "gltf_data.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <random>

namespace vkphong::import {
namespace {

// Imports `count` mutations of `original`, each with 1 to 4 bytes set to random values.
// Returns how many were refused (the rest imported).
int importMutations(const std::string& original, const std::string& name, int count) {
    const test::TempDir dir;
    std::mt19937 random(20261215);
    std::uniform_int_distribution<std::size_t> where(0, original.size() - 1);
    std::uniform_int_distribution<int> byte(0, 255), changes(1, 4);
    int refused = 0;
    for (int i = 0; i < count; ++i) {
        std::string bytes = original;
        for (int k = changes(random); k > 0; --k) bytes[where(random)] = static_cast<char>(byte(random));
        const auto file = dir.write(name, bytes);
        try {
            (void)scenefile::sceneForModel(file);
        } catch (const SceneError& e) {
            ++refused;
            EXPECT_TRUE(std::string(e.what()).starts_with(file.string() + ":")) << e.what();
        }
    }
    return refused;
}

TEST(GltfMutations, eachDamagedGlbImportsOrIsRefusedNamingTheFile) {
    const int refused = importMutations(io::readInputFile(test::gltfData("cube.glb")), "m.glb", 200);
    EXPECT_GT(refused, 0);  // the damage did reach the checks
}

TEST(GltfMutations, eachDamagedGltfImportsOrIsRefusedNamingTheFile) {
    const int refused = importMutations(io::readInputFile(test::gltfData("quantized.gltf")), "m.gltf", 200);
    EXPECT_GT(refused, 0);
}

}  // namespace
}  // namespace vkphong::import
