#include "render/instrument_pipelines.h"

#include "builtin_variants.h"
#include "shader_interface_table.h"

#include "gpu/pipeline.h"
#include "gpu/shader.h"

namespace vkphong::render {
namespace {

// What decides an Ids pipeline: the rest of the key (lights, mode, term, interpolation)
// changes no coverage, so one pipeline serves every shading choice.
ProgramKey coverageKey(const ProgramKey& key) {
    ProgramKey out;
    out.maps = key.maps;
    out.alphaMode = key.alphaMode;
    out.primitive = key.primitive;
    return out;
}

}  // namespace

InstrumentPipelines::InstrumentPipelines(VkDevice device, VkPipelineLayout layout, VkFormat depthFormat,
                                         VkPipelineCache cache)
    : device_(device), layout_(layout), depthFormat_(depthFormat), cache_(cache) {
    const ShaderWords ids = instrumentPair(), probe = probePair();
    ids_ = {gpu::makeShaderModule(device, ids.vertex), gpu::makeShaderModule(device, ids.fragment)};
    probe_ = {gpu::makeShaderModule(device, probe.vertex), gpu::makeShaderModule(device, probe.fragment)};
}

VkPipeline InstrumentPipelines::pipeline(Kind kind, const ProgramKey& asked) {
    const ProgramKey key = kind == Kind::Ids ? coverageKey(asked) : asked;
    auto found = pipelines_.find({kind, key});
    if (found == pipelines_.end()) found = pipelines_.emplace(std::pair(kind, key), build(kind, key)).first;
    return found->second.get();
}

// Ids: depth tested and written, every surface alike (a blended one too: the nearest
// surface drawn is what the pixel shows). Probe: no depth test; the shader itself keeps
// only the fragment at the depth the Ids pass found.
gpu::UniquePipeline InstrumentPipelines::build(Kind kind, const ProgramKey& key) const {
    const Modules& modules = kind == Kind::Ids ? ids_ : probe_;
    gpu::PipelineDesc desc{modules.vertex.get(), modules.fragment.get(), layout_, vertexLayout(), kInstrumentFormat,
                           kind == Kind::Ids ? depthFormat_ : VK_FORMAT_UNDEFINED};
    desc.specialization = specialization(key);
    desc.topology = topologyOf(key.primitive);
    desc.cache = cache_;
    return gpu::makeGraphicsPipeline(device_, desc);
}

}  // namespace vkphong::render
