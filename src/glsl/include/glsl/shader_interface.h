// What a shader expects from the host (push constants, descriptors, vertex inputs,
// varyings, colour outputs), read from glslang's reflection when it is compiled, and the
// check of it against what the host provides, given as the same plain data (vkphong's
// is src/render/shader_interface_table.h). A mismatch becomes a "file: message" error
// naming the member or binding and both sides, instead of a validation-layer message
// or undefined reads at draw time (docs/shaders.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace glslang {
class TProgram;
}

namespace vkphong::glsl {

enum class ShaderStage { Vertex, Fragment };

// One leaf of the push-constant block: a member, or a path into a struct member.
struct PushMember {
    std::string name;  // "model", "light.color"
    uint32_t offset = 0;
    std::string type;  // GLSL spelling: "mat4", "uint", "vec4[2]"
    bool rowMajor = false;
    std::string where;  // "file:line" of the declaration, when glslang knows it
};

enum class DescriptorType {
    UniformBuffer,
    StorageBuffer,
    CombinedImageSampler,
    SampledImage,
    Sampler,
    StorageImage,
    UniformTexelBuffer,
    StorageTexelBuffer,
    InputAttachment,
    AccelerationStructure,
    Other,
};

// "uniform buffer", "combined image sampler", ...
std::string_view describe(DescriptorType type);

// A top-level member of a storage buffer block, and its array stride (0: not an array).
struct BufferMember {
    std::string name;
    uint32_t arrayStride = 0;
};

struct Descriptor {
    uint32_t set = 0;
    uint32_t binding = 0;
    DescriptorType type = DescriptorType::Other;
    std::string name;    // block name ("Frame") or variable name ("tex")
    uint32_t count = 1;  // descriptors in the binding; 0: a runtime-sized array
    uint32_t size = 0;   // bytes, for buffer blocks (a runtime array counts one element)
    std::vector<BufferMember> members;  // storage buffers
};

// A vertex input, a varying or a colour output: one `layout(location = N)` variable.
struct StageVariable {
    std::string name;
    uint32_t location = 0;
    std::string type;        // "vec3", "GpuMaterial"
    uint32_t locations = 1;  // how many locations it occupies (a GpuMaterial: 4)
    // Outputs: some instruction in a function uses the variable (its SPIR-V), so it may
    // be written. False means it never is: the attachment would get undefined values.
    bool used = true;
};

struct ShaderInterface {
    std::string pushBlock;  // block name; empty: the shader reads no push constants
    uint32_t pushSize = 0;  // bytes up to the end of its last member
    std::vector<PushMember> push;
    std::vector<Descriptor> descriptors;
    std::vector<StageVariable> inputs;   // vertex: attributes; fragment: varyings
    std::vector<StageVariable> outputs;  // vertex: varyings; fragment: colour outputs
};

// What a linked single-stage program uses: blocks, samplers and images that main() can
// reach (an unused declaration is not part of the pipeline's interface), and every
// declared input and output; `spirv`, the program's code, tells which outputs are used.
// compileGlsl calls this; nullopt if glslang cannot reflect.
std::optional<ShaderInterface> reflectInterface(glslang::TProgram& program, std::span<const uint32_t> spirv);

// Every way `shader` disagrees with `host`, one "file: message" (or "file:line:
// message") per mismatch. A shader may use a subset of the host interface. `host` lists
// the push block's name, size and members, the descriptors (a storage buffer's one
// array member with its stride), the vertex attributes, and the colour attachment as
// the first output.
std::vector<std::string> checkInterface(const std::filesystem::path& file, ShaderStage stage,
                                        const ShaderInterface& shader, const ShaderInterface& host);

// The fragment shader's inputs against what the vertex shader it runs with writes:
// each input needs an output at the same location with the same type. `vertexName`
// names that shader in the messages ("phong.vert").
std::vector<std::string> checkVaryings(const std::filesystem::path& fragmentFile, const ShaderInterface& fragment,
                                       const std::string& vertexName, const ShaderInterface& vertex);

}  // namespace vkphong::glsl
