// The pipelines of the instruments (docs/instruments.md): the ID and depth pass, which
// draws every draw writing its index + 1 and its eye-space depth into one R32G32_UINT
// image with a depth test of its own, and the probe, which draws one draw over one pixel
// recording the terms of the equation there (shared.h's GpuProbe). Both are built from
// the built-in phong shaders compiled for them, on first use per key, and kept.
#pragma once

#include "render/program_cache.h"

#include "gpu/handle.h"

#include <map>
#include <utility>

namespace vkphong::render {

// The instrument image's format: x the draw index + 1 (0: background), y the eye depth's
// float bits (+infinity's for background).
inline constexpr VkFormat kInstrumentFormat = VK_FORMAT_R32G32_UINT;

class InstrumentPipelines {
public:
    enum class Kind { Ids, Probe };

    // `cache`: the renderer's pipeline cache (or none).
    InstrumentPipelines(VkDevice device, VkPipelineLayout layout, VkFormat depthFormat,
                        VkPipelineCache cache = VK_NULL_HANDLE);

    // Ids: the draw's maps, alpha mode and primitive matter (coverage); Probe: the whole key.
    VkPipeline pipeline(Kind kind, const ProgramKey& key);

private:
    struct Modules {
        gpu::UniqueShaderModule vertex, fragment;
    };
    gpu::UniquePipeline build(Kind kind, const ProgramKey& key) const;

    VkDevice device_;
    VkPipelineLayout layout_;
    VkFormat depthFormat_;
    VkPipelineCache cache_;
    Modules ids_, probe_;
    std::map<std::pair<Kind, ProgramKey>, gpu::UniquePipeline> pipelines_;
};

}  // namespace vkphong::render
