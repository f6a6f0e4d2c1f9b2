// The program cache's key: one named field per specialization constant, each its own
// key (a pipeline per value) and each at its constant id. No device needed.
#include "render/program_cache.h"

#include <gtest/gtest.h>

#include <functional>
#include <set>

namespace vkphong::render {
namespace {

const ProgramKey kBase{2, SHADING_PHONG, INTERPOLATION_PHONG, TERM_ALL, 0, ALPHA_OPAQUE, false};

TEST(ProgramKey, eachNamedFieldMakesADistinctKey) {
    const std::vector<std::function<void(ProgramKey&)>> changes{
        [](ProgramKey& k) { k.lightCount = 3; }, [](ProgramKey& k) { k.mode = SHADING_DIFFUSE; },
        [](ProgramKey& k) { k.interpolation = INTERPOLATION_GOURAUD; }, [](ProgramKey& k) { k.term = TERM_AMBIENT; },
        [](ProgramKey& k) { k.maps = MAP_BASE_COLOR; }, [](ProgramKey& k) { k.maps = MAP_NORMAL; },
        [](ProgramKey& k) { k.alphaMode = ALPHA_MASK; }, [](ProgramKey& k) { k.alphaMode = ALPHA_BLEND; },
        [](ProgramKey& k) { k.colored = true; },
        [](ProgramKey& k) { k.primitive = PRIMITIVE_LINES; }};
    std::set<ProgramKey> keys{kBase};
    for (const auto& change : changes) {
        ProgramKey key = kBase;
        change(key);
        EXPECT_NE(key, kBase);
        EXPECT_TRUE(keys.insert(key).second) << "a field shares another's key";
    }
    EXPECT_EQ(keys.size(), 11u);
}

TEST(ProgramKey, eachFieldIsItsSpecializationConstant) {
    const std::vector<uint32_t> values = specialization({5, SHADING_DIFFUSE, INTERPOLATION_GOURAUD, TERM_AMBIENT,
                                                         MAP_BASE_COLOR | MAP_OCCLUSION, ALPHA_MASK, true, PRIMITIVE_POINTS});
    ASSERT_EQ(values.size(), std::size_t(SPEC_PRIMITIVE + 1));
    EXPECT_EQ(values[SPEC_LIGHT_COUNT], 5u);
    EXPECT_EQ(values[SPEC_SHADING_MODE], SHADING_DIFFUSE);
    EXPECT_EQ(values[SPEC_INTERPOLATION], INTERPOLATION_GOURAUD);
    EXPECT_EQ(values[SPEC_TERM], TERM_AMBIENT);
    EXPECT_EQ(values[SPEC_MAPS], MAP_BASE_COLOR | MAP_OCCLUSION);
    EXPECT_EQ(values[SPEC_ALPHA_MODE], ALPHA_MASK);
    EXPECT_EQ(values[SPEC_PRIMITIVE], PRIMITIVE_POINTS);
}

TEST(ProgramKey, aFramesKeyIsItsCountsWithoutMapsOpaqueAndUncoloured) {
    shader::FrameUniforms frame{};
    frame.counts = glm::uvec4(4, SHADING_PHONG, INTERPOLATION_FLAT, TERM_SPECULAR);
    const ProgramKey key = programKey(frame);
    EXPECT_EQ(key, (ProgramKey{4, SHADING_PHONG, INTERPOLATION_FLAT, TERM_SPECULAR, 0, ALPHA_OPAQUE, false}));
}

}  // namespace
}  // namespace vkphong::render
