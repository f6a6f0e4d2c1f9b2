// The Params values (glsl/user_values.h): defaults, --uniform, the bytes the shader reads
// at the reflected offsets, and what a hot reload keeps.
#include "glsl/user_values.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

namespace vkphong::glsl {
namespace {

UserMember member(std::string name, UserType type, uint32_t offset, std::vector<float> value = {}) {
    UserMember m;
    m.name = std::move(name);
    m.type = type;
    m.offset = offset;
    m.defaultValue = std::move(value);
    return m;
}

// float gain (0) default 0.5; vec3 tint (16); int bands (28) default 3: std140 offsets.
UserInputs block() {
    UserInputs in;
    in.paramsSize = 32;
    in.members = {member("gain", UserType::Float, 0, {0.5f}), member("tint", UserType::Vec3, 16),
                  member("bands", UserType::Int, 28, {3.0f})};
    return in;
}

float floatAt(const std::vector<std::byte>& bytes, std::size_t offset) {
    float v;
    std::memcpy(&v, bytes.data() + offset, 4);
    return v;
}

TEST(UserValues, bytesHoldEachMemberAtItsOffsetDefaultsOrZero) {
    UserValues values;
    values.adopt(block());
    const std::vector<std::byte> bytes = values.bytes();
    ASSERT_EQ(bytes.size(), 32u);
    EXPECT_EQ(floatAt(bytes, 0), 0.5f);
    EXPECT_EQ(floatAt(bytes, 16), 0.0f) << "no default: 0";
    std::int32_t bands;
    std::memcpy(&bands, bytes.data() + 28, 4);
    EXPECT_EQ(bands, 3) << "an int is stored as an int";
}

TEST(UserValues, setTakesOneNumberForAllOrOnePerComponent) {
    UserValues values;
    values.adopt(block());
    values.set("tint", std::vector<float>{0.25f});
    EXPECT_EQ(std::vector<float>(values.value(1).begin(), values.value(1).end()), (std::vector<float>{0.25f, 0.25f, 0.25f}));
    values.set("tint", std::vector<float>{1, 2, 3});
    EXPECT_EQ(floatAt(values.bytes(), 24), 3.0f);
    EXPECT_THROW(values.set("tint", std::vector<float>{1, 2}), UserValueError);
    EXPECT_THROW(values.set("bands", std::vector<float>{1.5f}), UserValueError);
    EXPECT_THROW(values.set("nope", std::vector<float>{1}), UserValueError);
}

// A reload that keeps a member (same name and type) keeps its value, wherever it moved;
// one whose type changed starts again at its default; a removed one is gone.
TEST(UserValues, aReloadKeepsTheValuesOfMembersThatStay) {
    UserValues values;
    values.adopt(block());
    values.set("gain", std::vector<float>{1.5f});
    values.set("tint", std::vector<float>{0.1f, 0.2f, 0.3f});
    values.set("bands", std::vector<float>{7});
    UserInputs edited;
    edited.paramsSize = 32;
    edited.members = {member("tint", UserType::Vec3, 0), member("gain", UserType::Float, 12, {0.5f}),
                      member("bands", UserType::Vec2, 16, {1, 1})};
    values.adopt(edited);
    ASSERT_EQ(values.members().size(), 3u);
    EXPECT_EQ(floatAt(values.bytes(), 8), 0.3f) << "tint kept, now at 0";
    EXPECT_EQ(floatAt(values.bytes(), 12), 1.5f) << "gain kept, now at 12";
    EXPECT_EQ(floatAt(values.bytes(), 16), 1.0f) << "bands is a vec2 now: its default";
    UserInputs removed = edited;
    removed.members.erase(removed.members.begin());
    values.adopt(removed);
    values.adopt(edited);
    EXPECT_EQ(floatAt(values.bytes(), 8), 0.0f) << "tint came back after being removed: its default, 0";
}

TEST(UserValues, parseUniformReadsNameAndNumbers) {
    EXPECT_EQ(parseUniform("tint=1,0.5,+2").second, (std::vector<float>{1.0f, 0.5f, 2.0f}));
    EXPECT_EQ(parseUniform("gain=-3").first, "gain");
    for (const char* bad : {"gain", "=1", "gain=", "gain=1,", "gain=x", "gain=inf", "gain=1 "})
        EXPECT_THROW(parseUniform(bad), UserValueError) << bad;
}

}  // namespace
}  // namespace vkphong::glsl
