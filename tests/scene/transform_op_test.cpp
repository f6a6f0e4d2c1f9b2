// The compact TransformOp (scene/matrix_values.h): a matrix's 16 values out of line, so
// that a translate, rotate or scale stays small. Every kind of op, built by value, gives
// the matrix it gave when the 16 values were inline; copies are deep; reading an op that
// holds no matrix allocates none.
#include "scene/traverse.h"

#include "test_util.h"

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <type_traits>
#include <vector>

namespace vkphong::scene {
namespace {

using test::expectNear;

Value number(float x) { return Value{x, std::nullopt, false}; }

TransformOp vectorOp(TransformOp::Kind kind, float x, float y, float z, Value angle = {}) {
    TransformOp op;
    op.kind = kind;
    op.vector = {number(x), number(y), number(z)};
    op.angle = angle;
    return op;
}

glm::dmat4 applied(const Transform& t, const std::vector<float>& parameters = {}) {
    MatrixStack stack;
    apply(t, parameters, stack);
    return stack.top();
}

TEST(TransformOp, isSmallEnoughForATranslateWithoutTheMatrixInline) {
    // 16 inline Values made every op 324 bytes; a translate needs its kind and 4 Values.
    EXPECT_LE(sizeof(TransformOp), 96u);
}

TEST(TransformOp, translateRotateAndScaleGiveTheirClosedForms) {
    using Kind = TransformOp::Kind;
    expectNear(applied({vectorOp(Kind::Translate, 1, -2, 3)}), test::T(1, -2, 3), 0.0);
    expectNear(applied({vectorOp(Kind::Scale, 2, 3, 4)}), test::S(2, 3, 4), 0.0);
    expectNear(applied({vectorOp(Kind::Rotate, 0, 0, 1, number(30))}), test::Rz(30), 1e-6);
    const glm::quat q = glm::normalize(glm::quat(0.9f, 0.1f, 0.3f, -0.2f));  // w x y z
    expectNear(applied({vectorOp(Kind::Quaternion, q.x, q.y, q.z, number(q.w))}), glm::dmat4(glm::mat4_cast(q)), 1e-6);
}

TEST(TransformOp, matrixIsColumnMajorWithParameters) {
    TransformOp op;
    op.kind = TransformOp::Kind::Matrix;
    for (std::size_t i = 0; i < 16; ++i) op.matrix[i] = number(i % 5 == 0 ? 1.0f : 0.0f);
    op.matrix[12] = Value{0.0f, 0u, true};  // -tx
    op.matrix[13] = number(5);
    expectNear(applied({op}, {4.0f}), test::T(-4, 5, 0), 0.0);
}

TEST(TransformOp, opsOtherThanMatrixReadSixteenDefaultValuesAndHoldNone) {
    const TransformOp op = vectorOp(TransformOp::Kind::Translate, 1, 2, 3);
    EXPECT_EQ(op.matrix.size(), 16u);
    std::size_t n = 0;
    for (const Value& v : op.matrix) {
        EXPECT_EQ(v.number, 0.0f);
        EXPECT_FALSE(v.parameter);
        ++n;
    }
    EXPECT_EQ(n, 16u);
    EXPECT_FALSE(op.matrix.held()) << "reading must not allocate";
}

TEST(TransformOp, copiesAreDeepAndMovesLeaveTheValues) {
    TransformOp a;
    a.kind = TransformOp::Kind::Matrix;
    a.matrix[3] = number(7);
    TransformOp b = a;
    b.matrix[3] = number(8);
    EXPECT_EQ(a.matrix[3].number, 7.0f);
    EXPECT_EQ(b.matrix[3].number, 8.0f);
    b = a;
    EXPECT_EQ(b.matrix[3].number, 7.0f);
    const TransformOp c = std::move(b);
    EXPECT_EQ(c.matrix[3].number, 7.0f);
    const TransformOp none = vectorOp(TransformOp::Kind::Scale, 1, 1, 1);
    TransformOp copied = none;
    EXPECT_FALSE(copied.matrix.held());
    static_assert(std::is_nothrow_move_constructible_v<TransformOp>, "vectors of ops move, not copy, as they grow");
}

}  // namespace
}  // namespace vkphong::scene
