// The shader playground's full-screen pass (docs/shaders.md, "No scene" and "The post
// pass"): one fragment shader over the whole image, drawn as one triangle by the built-in
// shaders/screen.vert. After a scene it is the post pass (--post), which reads the lit
// image and its depth at set 3; with no scene, the --frag shader is the image.
#pragma once

#include "gpu/handle.h"

#include <cstdint>
#include <vector>

namespace vkphong::render {

class ScreenPass {
public:
    // `layout`: the renderer's pipeline layout (sets 0-3); `color`: the target's format;
    // `cache`: the renderer's pipeline cache (or none).
    ScreenPass(VkDevice device, VkPipelineLayout layout, VkFormat color, const std::vector<uint32_t>& fragment,
               VkPipelineCache cache = VK_NULL_HANDLE);

    // Builds the new shader's pipeline first: if that throws, the old one stays.
    void setShader(const std::vector<uint32_t>& fragment);

    // Inside dynamic rendering to a target of `extent` with no depth attachment, the
    // descriptor sets it reads already bound: draws the triangle, inside `scissor`.
    void record(VkCommandBuffer cmd, VkExtent2D extent, const VkRect2D& scissor) const;

private:
    struct Program {
        gpu::UniqueShaderModule fragment;
        gpu::UniquePipeline pipeline;  // after the module it is built from: destroyed first
    };
    Program build(const std::vector<uint32_t>& fragment) const;

    VkDevice device_;
    VkPipelineLayout layout_;
    VkFormat color_;
    VkPipelineCache cache_;
    gpu::UniqueShaderModule vertex_;
    Program program_;
};

}  // namespace vkphong::render
