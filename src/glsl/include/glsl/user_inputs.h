// What a playground shader lets its user set (docs/shaders.md, "User uniforms: the
// Params block"): the members of its Params block (set 2 binding 0) with the range and
// default from the comment on each member's line, its textures (set 2, bindings 1 and
// up), and whether it reads the shading mode, interpolation and term at all, so the
// viewer can show sliders and warn about options the shader ignores. Plain data: the
// compiler fills it from glslang (CompileResult::userInputs).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vkphong::glsl {

// The member types the Params block takes (the panel has a control for each).
enum class UserType { Float, Int, Vec2, Vec3, Vec4 };
std::string_view glslName(UserType type);  // "float", "int", "vec2", ...
uint32_t componentCount(UserType type);    // 1, 1, 2, 3, 4

struct UserRange {
    float min = 0, max = 1;
};

struct UserMember {
    std::string name;  // "wobble"
    UserType type = UserType::Float;
    uint32_t offset = 0;            // bytes into the Params block (std140, as glslang lays it out)
    std::optional<UserRange> range;  // from "// range MIN MAX"
    // From "default D" (a vector: "default 1,0.5,0"): componentCount values; empty: none.
    std::vector<float> defaultValue;
    std::string where;  // "file:line" of the member's declaration
    bool live = true;   // false: main() never reads it (glslang's reflection drops it)
};

struct UserSampler {
    std::string name;
    uint32_t binding = 0;
    std::string where;  // "file:line" of its declaration, else of its first use
};

struct UserInputs {
    uint32_t paramsSize = 0;            // bytes of the Params block; 0: the shader declares none
    std::vector<UserMember> members;    // declaration order, dead ones included
    std::vector<UserSampler> samplers;  // set 2, binding >= 1, that main() uses
    // Whether the code reads the shading mode, interpolation or term: the specialization
    // constants SPEC_SHADING_MODE / SPEC_INTERPOLATION / SPEC_TERM (ids 1, 2, 3 in
    // shared.h) used by any instruction, or frame.counts read (its y, z, w).
    bool readsShading = false, readsInterpolation = false, readsTerm = false;
};

}  // namespace vkphong::glsl
