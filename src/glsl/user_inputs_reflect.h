// Fills CompileResult::userInputs from a linked single-stage program (glsl_compiler.cpp
// calls it with the reflection's interface and the host's).
#pragma once

#include "glsl/shader_interface.h"
#include "glsl/user_inputs.h"

#include <glslang/MachineIndependent/localintermediate.h>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace vkphong::glsl {

// The Params block's members (all declared, live or not, with their comments), the set-2
// textures main() uses, and the mode reads. Returns the errors ("file:line: message"):
// a member type outside the list, a bad comment, a set-2 declaration the host cannot
// bind, each unless checkInterface already reports that binding. `sources`: the shader
// and the files it included, where a sampler's declaration line is looked up.
std::vector<std::string> reflectUserInputs(const glslang::TIntermediate& intermediate, std::span<const uint32_t> spirv,
                                           const ShaderInterface& shader, const ShaderInterface& host,
                                           const std::vector<std::filesystem::path>& sources, UserInputs& into);

// Whether the SPIR-V uses the specialization constants of the shading mode,
// interpolation and term (sets those flags of `into`).
void findSpecConstantReads(std::span<const uint32_t> spirv, UserInputs& into);

}  // namespace vkphong::glsl
