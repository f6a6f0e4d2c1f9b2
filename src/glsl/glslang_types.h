// Helpers on glslang's types and on SPIR-V words that the interface reflection
// (shader_interface.cpp) and the user inputs' (user_inputs.cpp) share.
#pragma once

#include <glslang/Include/Types.h>
#include <glslang/SPIRV/spirv.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>

namespace vkphong::glsl {

// The type as GLSL spells it: "mat4", "uvec4", "GpuMaterial", "sampler2D", "vec4[3]".
std::string typeName(const glslang::TType& type);

// Whether word `i` of an instruction in a function is a literal, for those that carry
// small numbers an id could equal. Elsewhere a literal may pass for an id, which can
// only count an id as used: a shader is never refused for it.
bool isLiteralWord(spv::Op op, std::size_t i);

// Calls `visit(op, words, inFunction)` for each instruction of a module after its
// header (words[0] the opcode word; inFunction from the first OpFunction on, as
// functions come last); stops at a malformed instruction, which glslang never writes.
void forEachInstruction(std::span<const uint32_t> spirv,
                        const std::function<void(spv::Op, std::span<const uint32_t>, bool)>& visit);

}  // namespace vkphong::glsl
