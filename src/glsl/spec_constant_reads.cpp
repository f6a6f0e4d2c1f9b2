#include "glslang_types.h"
#include "user_inputs_reflect.h"

#include <map>

namespace vkphong::glsl {
namespace {

// shared.h's SPEC_SHADING_MODE, SPEC_INTERPOLATION and SPEC_TERM (the glsl room does
// not include shared.h; user_inputs_test compiles the real shaders against these).
constexpr uint32_t kSpecShadingMode = 1, kSpecInterpolation = 2, kSpecTerm = 3;

// The words of an instruction that may name an id another instruction defines: in a
// function, all but the literals; outside, the operands of constants built from other
// constants and an array's length (the declarations, names and decorations refer to an
// id without reading it).
bool mayReadIds(spv::Op op, bool inFunction) {
    if (inFunction) return op != spv::OpLine && op != spv::OpNoLine;
    return op == spv::OpSpecConstantOp || op == spv::OpSpecConstantComposite || op == spv::OpConstantComposite ||
           op == spv::OpTypeArray;
}

bool isOperand(spv::Op op, std::size_t i, bool inFunction) {
    if (op == spv::OpSpecConstantOp) return i >= 4;  // word 3: the opcode, a literal
    return i >= (inFunction ? 1u : 3u) && !isLiteralWord(op, i);
}

}  // namespace

void findSpecConstantReads(std::span<const uint32_t> spirv, UserInputs& into) {
    std::map<uint32_t, bool*> flags;  // the constant's id -> its flag
    forEachInstruction(spirv, [&](spv::Op op, std::span<const uint32_t> words, bool inFunction) {
        if (op == spv::OpDecorate && words.size() >= 4 && words[2] == spv::DecorationSpecId) {
            if (words[3] == kSpecShadingMode) flags[words[1]] = &into.readsShading;
            if (words[3] == kSpecInterpolation) flags[words[1]] = &into.readsInterpolation;
            if (words[3] == kSpecTerm) flags[words[1]] = &into.readsTerm;
        }
        if (!mayReadIds(op, inFunction)) return;
        for (std::size_t i = 1; i < words.size(); ++i)
            if (const auto flag = flags.find(words[i]); flag != flags.end() && isOperand(op, i, inFunction))
                *flag->second = true;
    });
}

}  // namespace vkphong::glsl
