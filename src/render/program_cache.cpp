#include "render/program_cache.h"

#include "builtin_variants.h"
#include "shader_interface_table.h"

#include "gpu/shader.h"

#include <stdexcept>

namespace vkphong::render {

ProgramKey programKey(const shader::FrameUniforms& frame) {
    // counts = (lights, mode, interpolation, term).
    return {frame.counts.x, frame.counts.y, frame.counts.z, frame.counts.w};
}

VkPrimitiveTopology topologyOf(uint32_t primitive) {
    return primitive == PRIMITIVE_LINES    ? VK_PRIMITIVE_TOPOLOGY_LINE_LIST
           : primitive == PRIMITIVE_POINTS ? VK_PRIMITIVE_TOPOLOGY_POINT_LIST
                                           : VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
}

std::vector<uint32_t> specialization(const ProgramKey& key) {
    std::vector<uint32_t> values(SPEC_PRIMITIVE + 1);
    values[SPEC_LIGHT_COUNT] = key.lightCount;
    values[SPEC_SHADING_MODE] = key.mode;
    values[SPEC_INTERPOLATION] = key.interpolation;
    values[SPEC_TERM] = key.term;
    values[SPEC_MAPS] = key.maps;
    values[SPEC_ALPHA_MODE] = key.alphaMode;
    values[SPEC_PRIMITIVE] = key.primitive;
    return values;
}

ProgramCache::ProgramCache(VkDevice device, const PipelineTarget& target, const ShaderCode& shaders,
                           bool leanBuiltins, bool vertexFed)
    : device_(device),
      target_(target),
      leanBuiltins_(leanBuiltins),
      vertexFed_(vertexFed),
      program_(makeProgram(shaders)) {}

ProgramCache::Program ProgramCache::makeProgram(const ShaderCode& shaders) const {
    Program program;
    program.modules = {gpu::makeShaderModule(device_, shaders.vertex), gpu::makeShaderModule(device_, shaders.fragment)};
    program.vertexLayout = vertexLayout(shaders.vertexInputs);
    program.lean = leanBuiltins_ && isBuiltinPair(shaders.vertex, shaders.fragment);
    // A custom stage may read the push constants and buffers the vertex-fed layout hides.
    if (vertexFed_ && !program.lean) throw std::logic_error("a vertex-fed renderer draws the built-in shaders only");
    return program;
}

// The lean pair for `key` (builtin_variants.h), its modules made on first use.
const ProgramCache::ModulePair& ProgramCache::leanModules(const ProgramKey& key) {
    const LeanChoice choice{key.interpolation == INTERPOLATION_GOURAUD, key.maps != 0, key.colored};
    auto found = leanModules_.find(choice);
    if (found == leanModules_.end()) {
        if (vertexFed_ && choice.textured) throw std::logic_error("a vertex-fed renderer draws no maps");
        const ShaderWords words = vertexFed_ ? vertexFedPair(choice.gouraud, choice.colored)
                                             : leanBuiltinPair(choice.gouraud, choice.textured, choice.colored);
        ModulePair modules{gpu::makeShaderModule(device_, words.vertex), gpu::makeShaderModule(device_, words.fragment)};
        found = leanModules_.emplace(choice, std::move(modules)).first;
    }
    return found->second;
}

gpu::UniquePipeline ProgramCache::build(const Program& program, const ProgramKey& key) {
    const ModulePair& modules = program.lean ? leanModules(key) : program.modules;
    gpu::PipelineDesc desc{modules.vertex.get(), modules.fragment.get(), target_.layout, program.vertexLayout,
                           target_.color,        target_.depth,          target_.samples};
    desc.specialization = specialization(key);
    desc.topology = topologyOf(key.primitive);
    desc.blend = key.alphaMode == ALPHA_BLEND;
    desc.cache = target_.cache;
    return gpu::makeGraphicsPipeline(device_, desc);
}

VkPipeline ProgramCache::pipeline(const ProgramKey& asked) {
    ProgramKey key = asked;
    if (!program_.lean) key.colored = false;  // only the lean pairs differ by it: one pipeline, not two
    lastKey_ = key;
    auto found = program_.pipelines.find(key);
    if (found == program_.pipelines.end()) found = program_.pipelines.emplace(key, build(program_, key)).first;
    return found->second.get();
}

void ProgramCache::setShaders(const ShaderCode& shaders) {
    Program next = makeProgram(shaders);
    if (lastKey_) next.pipelines.emplace(*lastKey_, build(next, *lastKey_));
    // Nothing has thrown: commit. The old program goes whole when `next` does.
    std::swap(program_, next);
}

}  // namespace vkphong::render
