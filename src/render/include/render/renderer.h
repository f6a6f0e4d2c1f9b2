// The renderer core shared by capture and the viewer: it owns an offscreen 8-bit
// RGBA colour target, UNORM or SRGB by the colour encoding (plus depth, plus a multisampled target when
// samples > 1), records the drawing of a DrawList into it with dynamic rendering
// into the caller's command buffer, and leaves it ready to be read back (capture.h)
// or copied to a swapchain image (the viewer).
#pragma once

#include "render/instrument_pipelines.h"
#include "render/program_cache.h"
#include "render/scene_buffers.h"
#include "render/scene_textures.h"
#include "render/screen_pass.h"
#include "render/user_set.h"
#include "shared.h"

#include "gpu/device.h"
#include "gpu/image.h"
#include "gpu/pipeline.h"
#include "gpu/pipeline_cache.h"
#include "scene/traverse.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace vkphong::render {

struct RendererConfig {
    VkExtent2D extent{1280, 720};
    uint32_t samples = 1;  // 1 = no multisampling
    ShaderCode shaders = builtinShaders();
    uint32_t framesInFlight = 1;  // uniform buffer slots: one per frame in flight
    // An 8-bit UNORM format; the viewer asks for its swapchain's (B8G8R8A8) so the final
    // copy is a plain copy, not a converting blit. Same bytes per channel either way.
    VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM;
    // docs/scene_format.md, "Colour encoding". Linear: textures sampled as stored, the
    // target is colorFormat and holds I as computed. Srgb: the scene's colour textures
    // (Texture::srgb) sampled decoded, and the target is colorFormat's SRGB twin, so the
    // hardware encodes what the shaders write (blending in linear); the bytes read back
    // or copied to the swapchain are the encoded ones either way.
    scene::ColorEncoding encoding = scene::ColorEncoding::Linear;
    // With the built-in pair, each pipeline is built from the lean pair for its
    // interpolation and texturing (builtin_variants.h); false: the full pair (tests
    // compare the two).
    bool leanBuiltins = true;
    // The shader playground (screen_pass.h): a fragment shader drawn over the whole image
    // after the scene, reading the lit image and its depth (--post); or, with noScene, the
    // --frag shader as the whole image, no scene drawn (setScene need not be called).
    std::optional<std::vector<uint32_t>> screenShader;
    bool noScene = false;
    UserSetContents user;  // the shaders' Params and --texture images to start with
    // The instruments (docs/instruments.md): after the scene, an ID and depth pass at one
    // sample per pixel into instrumentImage(), and recordProbe. The built-in shaders only.
    bool instruments = false;
    // The folder of the pipeline cache's file (gpu/pipeline_cache_file.h; capture gives
    // gpu::pipelineCacheFolder's), named by the device and shaderHash(config): read when
    // the renderer is made, written by savePipelineCache. None: the cache is in memory only.
    std::optional<std::filesystem::path> pipelineCacheFolder;
    // Every scene this renderer is given has plainMaterials (render/vertex_fed.h; capture
    // sets it from the scene). With the built-in shaders, the lean pairs, no screen shader
    // and no instruments, the renderer is then vertex-fed: its push constants and material
    // buffers are the vertex stage's alone, and setScene refuses a scene with maps or alpha.
    bool plainMaterials = false;
};

// The pixel the probe reports (0,0 top left) and what the instrument pass found there.
struct ProbeTarget {
    uint32_t drawIndex = 0;  // in the DrawList
    VkOffset2D pixel{0, 0};
    uint32_t depthBits = 0;  // the instrument image's y at the pixel
};

// A part of a frame: the primitives (triangles, lines, points) [first, end) of a draw
// list, counted through its draws in order (each draw's MeshRange::primitiveCount()). The first part clears the targets, the
// last resolves and leaves the colour target for reading; the default is the whole.
struct FramePart {
    uint64_t first = 0;
    uint64_t end = UINT64_MAX;
};

// A sample count the device cannot do: "4 samples: not supported by NAME (supported:
// 1, 4)"; the caller names where the count came from (the command line's --samples).
class SampleCountError : public std::invalid_argument {
public:
    SampleCountError(uint32_t samples, const std::string& problem)
        : std::invalid_argument(std::to_string(samples) + " samples: " + problem), samples_(samples), problem_(problem) {}
    uint32_t samples() const { return samples_; }
    const std::string& problem() const { return problem_; }

private:
    uint32_t samples_;
    std::string problem_;
};

// `samples` as the device's flag; SampleCountError if the device cannot do it.
VkSampleCountFlagBits checkedSampleCount(const gpu::Device& device, uint32_t samples);

class Renderer {
public:
    // Throws SampleCountError if the device cannot do `samples`.
    Renderer(const gpu::Device& device, const RendererConfig& config);

    void setScene(const scene::Scene& scene);  // uploads meshes, materials and textures
    // Swaps in new shaders. It builds their pipeline for the last frame's counts first,
    // so if that fails (throws) the renderer keeps its old shaders. The device must be idle.
    void setShaders(const ShaderCode& shaders);
    // Rewrites the material buffer (same count) after edits; the device must be idle.
    void updateMaterials(std::span<const scene::Material> materials) { scene_->updateMaterials(materials); }
    void resize(VkExtent2D extent);            // the device must be idle
    // Swaps in a new screen-pass shader (config.screenShader was given): if building its
    // pipeline throws, the old one stays. The device must be idle.
    void setScreenShader(const std::vector<uint32_t>& fragment);
    // The shader playground's set 2: the Params block's bytes and the --texture images.
    UserSet& userSet() { return *user_; }
    // Draws only inside `rect` from the next record on (pixel_printf.h: one pixel, so only
    // its fragments run); none: the whole image.
    void setScissor(std::optional<VkRect2D> rect) { scissor_ = rect; }

    // Records the frame into `cmd` using uniform slot `slot`; on completion the colour
    // target is in TRANSFER_SRC_OPTIMAL layout.
    void record(VkCommandBuffer cmd, uint32_t slot, const scene::DrawList& draws,
                const shader::FrameUniforms& frame, FramePart part = {});
    // With config.instruments: records the probe of `target` (after a record() of the same
    // draws and frame, whose instrument image it draws into); after the submission,
    // probeResult() holds the terms. Uses uniform slot `slot` as record() left it.
    void recordProbe(VkCommandBuffer cmd, uint32_t slot, const scene::DrawList& draws,
                     const shader::FrameUniforms& frame, const ProbeTarget& target);
    const shader::GpuProbe& probeResult() const;
    // The instrument image (kInstrumentFormat) after record(), in TRANSFER_SRC_OPTIMAL.
    VkImage instrumentImage() const { return instruments_.get(); }
    VkImageView instrumentView() const { return instruments_.view(); }  // for sampling it (the viewer)
    bool hasInstruments() const { return instrumentPipelines_.has_value(); }
    // With config.instruments: whether record() runs the ID and depth pass (on at first).
    // The viewer turns it on only for the frames a view, an outline or a probe reads it:
    // the pass costs a fifth to a third of a frame. Off, the image keeps the last pass's.
    void setInstrumentPass(bool on) { instrumentPass_ = on; }

    // The primitives (triangles, lines, points) of `draws` in the scene's meshes.
    uint64_t primitiveCount(const scene::DrawList& draws) const;

    // An image of colorFormat() and extent() that recordInto draws into instead of the
    // renderer's own: the viewer's swapchain image, so no copy is needed to show it.
    struct ColorTarget {
        VkImage image = VK_NULL_HANDLE;
        VkImageView view = VK_NULL_HANDLE;
        VkFormat format = VK_FORMAT_UNDEFINED;
        VkExtent2D extent{};
    };
    // Whether recordInto can draw into `target`: the same format and extent, and no
    // screen pass (it reads and writes the renderer's own images).
    bool canRecordInto(const ColorTarget& target) const;
    // record() of a whole frame with `target` as the colour image: its old contents are
    // discarded, and it is left in COLOR_ATTACHMENT_OPTIMAL, written by the
    // COLOR_ATTACHMENT_OUTPUT stage. colorImage() keeps the last frame record() drew.
    // Throws std::logic_error unless canRecordInto(target). renderer_target.cpp.
    void recordInto(VkCommandBuffer cmd, uint32_t slot, const scene::DrawList& draws,
                    const shader::FrameUniforms& frame, const ColorTarget& target);

    VkImage colorImage() const { return color_.get(); }
    VkFormat colorFormat() const { return colorFormat_; }  // SRGB when encoding is srgb
    scene::ColorEncoding encoding() const { return encoding_; }
    VkExtent2D extent() const { return extent_; }

    // Writes the pipeline cache's file once a frame's pipelines are built (they are built
    // by the first record() that draws with them); whether it wrote. Never throws.
    bool savePipelineCache() const { return pipelineCache_->save(); }
    // Whether the pipeline cache began with the file's data.
    bool pipelineCacheLoaded() const { return pipelineCache_->loaded(); }
    // Whether the draws push to the vertex stage alone (RendererConfig::plainMaterials).
    bool vertexFed() const { return vertexFed_; }

private:
    void createTargets();
    void writeDescriptors();
    void writePostDescriptors();
    void beginRendering(VkCommandBuffer cmd, const glm::vec3& background, bool first, bool last) const;
    void prepareTargets(VkCommandBuffer cmd, bool first) const;
    // What a pass of drawAll draws with: the colour pass's programs, or an instrument
    // pipeline; `only`: that draw alone (the probe).
    struct DrawPass {
        std::optional<InstrumentPipelines::Kind> instrument;
        std::optional<std::size_t> only;
    };
    // A frame's draws in drawing order, and where each begins among its primitives.
    struct DrawSchedule {
        const scene::DrawList* draws = nullptr;  // the list it was made for
        std::vector<std::size_t> order;           // indices into the list, in drawing order
        std::vector<uint64_t> starts;  // starts[k]: the primitives before order[k]; back(): all
    };
    const DrawSchedule& scheduleFor(const scene::DrawList& draws, const shader::FrameUniforms& frame, bool firstPart);
    void bindGeometry(VkCommandBuffer cmd) const;  // viewport, scissor, the vertex and index buffers
    void drawAll(VkCommandBuffer cmd, uint32_t slot, const shader::FrameUniforms& frame, const scene::DrawList& draws,
                 FramePart part, DrawPass pass = {});
    void createInstrumentTargets(const std::string& size);
    void recordInstrumentPass(VkCommandBuffer cmd, uint32_t slot, const shader::FrameUniforms& frame,
                              const scene::DrawList& draws, FramePart part, bool first, bool last);
    void beginInstrumentRendering(VkCommandBuffer cmd, VkAttachmentLoadOp load, bool depth) const;
    void drawScreen(VkCommandBuffer cmd, uint32_t slot) const;
    void readScenePass(VkCommandBuffer cmd) const;  // the post pass's inputs, to sample
    void bindFrameSets(VkCommandBuffer cmd, uint32_t slot) const;
    bool post() const { return screen_.has_value() && !noScene_; }
    // What the scene pass renders into: color_, or with a post pass the image it reads.
    const gpu::Image& sceneColor() const { return post() ? lit_ : color_; }
    // The single-sampled image the scene pass writes: recordInto's target while it records.
    VkImage sceneColorImage() const { return target_ ? target_->image : sceneColor().get(); }
    VkImageView sceneColorView() const { return target_ ? target_->view : sceneColor().view(); }
    const gpu::Image& postDepth() const { return msaa_.get() ? depthResolve_ : depth_; }

    struct Slot {
        gpu::Buffer uniforms;
        VkDescriptorSet set = VK_NULL_HANDLE;
    };

    const gpu::Device& device_;
    VkExtent2D extent_;
    VkSampleCountFlagBits samples_;
    scene::ColorEncoding encoding_;
    VkFormat colorFormat_;
    VkFormat depthFormat_;
    bool vertexFed_;                 // render/vertex_fed.h
    VkShaderStageFlags pushStages_;  // the stages the draws push to: the vertex's alone when vertex-fed
    gpu::UniqueDescriptorSetLayout setLayout_;         // set kDescriptorSet: frame, materials
    gpu::UniqueDescriptorSetLayout textureSetLayout_;  // set kTextureSet: one texture
    gpu::UniqueDescriptorSetLayout userSetLayout_;     // set kUserSet: Params and --texture images
    gpu::UniqueDescriptorSetLayout postSetLayout_;     // set kPostSet: the post pass's inputs
    gpu::UniquePipelineLayout pipelineLayout_;
    std::optional<gpu::PipelineCache> pipelineCache_;  // what every pipeline below is built through
    std::optional<ProgramCache> programs_;  // the pipelines, specialised per frame and draw
    gpu::UniqueDescriptorPool descriptorPool_;
    std::vector<Slot> slots_;
    std::optional<SceneBuffers> scene_;
    std::optional<SceneTextures> textures_;
    std::optional<UserSet> user_;
    VkDescriptorSet userFrameSet_ = VK_NULL_HANDLE;  // the user set of the frame being recorded
    std::optional<ScreenPass> screen_;
    bool noScene_ = false;
    gpu::UniqueSampler postSampler_;
    gpu::UniqueDescriptorPool postPool_;
    VkDescriptorSet postSet_ = VK_NULL_HANDLE;
    glm::vec3 background_{0.0f};
    std::optional<VkRect2D> scissor_;
    DrawSchedule schedule_;  // of the frame being recorded (scheduleFor)
    std::optional<ColorTarget> target_;  // recordInto's, while it records
    gpu::Image color_;  // single-sampled: what is read back or presented
    gpu::Image msaa_;   // samples > 1 only: resolved into color_ (or lit_)
    gpu::Image depth_;
    gpu::Image lit_;           // with a post pass: the scene's image, which it samples
    gpu::Image depthResolve_;  // with a post pass and samples > 1: depth sample 0, sampled
    // The instruments (config.instruments): their pipelines, image and depth, one sample.
    std::optional<InstrumentPipelines> instrumentPipelines_;
    bool instrumentPass_ = true;
    gpu::Image instruments_;
    gpu::Image instrumentDepth_;
    gpu::Buffer probe_;  // GpuProbe, host-visible; set 0's BINDING_PROBE in every slot
};

}  // namespace vkphong::render
