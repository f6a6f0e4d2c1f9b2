// The pipelines a Renderer draws with and the shader modules they are built from: the
// given pair's, or, when the given pair is the built-in one, the lean built-in pair for
// each pipeline's interpolation, texturing and vertex colouring (builtin_variants.h). Each is built on
// first use and kept, so a mode switch in the viewer costs nothing after the first.
#pragma once

#include "shared.h"

#include "gpu/pipeline.h"

#include <compare>
#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace vkphong::render {

struct ShaderCode {
    std::vector<uint32_t> vertex, fragment;  // SPIR-V words
    // The attribute locations the vertex shader reads; none: all of the table's. The
    // pipeline feeds only these, so a shader written before an attribute was added
    // draws as before, without the validation layer's "not consumed" hints.
    std::optional<std::vector<uint32_t>> vertexInputs;
};
ShaderCode builtinShaders();  // shaders/phong.vert and phong.frag, built in

// What a pipeline is specialised for: the frame's counts, the draw's maps, alpha mode
// and primitive, the specialization constants SPEC_LIGHT_COUNT .. SPEC_PRIMITIVE of
// shaders/shared.h (the primitive also sets the pipeline's topology); and whether the
// draw's mesh has vertex colours, which only picks the lean pair (no constant: the full
// pair reads them either way).
struct ProgramKey {
    uint32_t lightCount = 0;
    uint32_t mode = 0;           // SHADING_*
    uint32_t interpolation = 0;  // INTERPOLATION_*
    uint32_t term = 0;           // TERM_*
    uint32_t maps = 0;           // MAP_* bits
    uint32_t alphaMode = 0;      // ALPHA_*: blending also sets the pipeline's blend and depth writes
    bool colored = false;
    uint32_t primitive = PRIMITIVE_TRIANGLES;  // PRIMITIVE_*

    auto operator<=>(const ProgramKey&) const = default;
};

// The key of a frame's draws (FrameUniforms::counts): triangles without maps, opaque, uncoloured.
ProgramKey programKey(const shader::FrameUniforms& frame);

// The pipeline topology of a PRIMITIVE_* value.
VkPrimitiveTopology topologyOf(uint32_t primitive);

// The specialization constants' values, by constant id (SPEC_*).
std::vector<uint32_t> specialization(const ProgramKey& key);

// What every pipeline of a cache renders into and with.
struct PipelineTarget {
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkFormat color = VK_FORMAT_UNDEFINED, depth = VK_FORMAT_UNDEFINED;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineCache cache = VK_NULL_HANDLE;  // the renderer's (gpu/pipeline_cache.h)
};

class ProgramCache {
public:
    // `leanBuiltins` false: the built-in pair draws with its full interface (tests compare).
    // `vertexFed` (render/vertex_fed.h): every pipeline is a vertex-fed pair's; `target`'s
    // layout gives the fragment stage no push constants or storage buffers, and shaders
    // other than the built-in pair are refused (std::logic_error).
    ProgramCache(VkDevice device, const PipelineTarget& target, const ShaderCode& shaders, bool leanBuiltins,
                 bool vertexFed = false);

    VkPipeline pipeline(const ProgramKey& key);  // built on first use, kept

    // Swaps in new shaders. It builds their pipeline for the last key used first, so if
    // that fails (throws) the cache keeps its old shaders and pipelines.
    void setShaders(const ShaderCode& shaders);

private:
    struct LeanChoice {
        bool gouraud, textured, colored;
        auto operator<=>(const LeanChoice&) const = default;
    };
    struct ModulePair {
        gpu::UniqueShaderModule vertex, fragment;
    };
    // One shader pair and what was built from it, replaced whole: its pipelines are
    // declared last, so they go before the modules they were built from.
    struct Program {
        ModulePair modules;
        gpu::VertexLayout vertexLayout;  // the table's attributes the vertex shader reads
        bool lean = false;               // the built-in pair: each pipeline takes a lean pair
        std::map<ProgramKey, gpu::UniquePipeline> pipelines;
    };

    Program makeProgram(const ShaderCode& shaders) const;
    gpu::UniquePipeline build(const Program& program, const ProgramKey& key);
    const ModulePair& leanModules(const ProgramKey& key);

    VkDevice device_;
    PipelineTarget target_;
    bool leanBuiltins_;
    bool vertexFed_;
    std::map<LeanChoice, ModulePair> leanModules_;  // made on first use
    Program program_;
    std::optional<ProgramKey> lastKey_;  // the last pipeline asked for
};

}  // namespace vkphong::render
