#include "render/renderer.h"
#include "render/vertex_fed.h"

#include "builtin_variants.h"
#include "draw_order.h"
#include "shader_hash.h"
#include "shader_interface_table.h"

#include "gpu/buffer.h"
#include "gpu/descriptors.h"
#include "gpu/memory.h"
#include "gpu/pipeline_cache_file.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

namespace vkphong::render {
namespace {

VkFormat chooseDepthFormat(const gpu::Device& device) {
    for (VkFormat format : {VK_FORMAT_D32_SFLOAT, VK_FORMAT_D24_UNORM_S8_UINT, VK_FORMAT_D16_UNORM}) {
        VkFormatProperties props;
        vkGetPhysicalDeviceFormatProperties(device.physical(), format, &props);
        if (props.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) return format;
    }
    throw std::runtime_error("the device offers no depth attachment format");
}

// The colour target's format: the asked UNORM one, or with srgb its SRGB twin (same
// bytes per texel, so copies to a UNORM swapchain image stay plain copies).
VkFormat targetFormat(VkFormat unorm, scene::ColorEncoding encoding) {
    if (encoding == scene::ColorEncoding::Linear) return unorm;
    switch (unorm) {
    case VK_FORMAT_R8G8B8A8_UNORM: return VK_FORMAT_R8G8B8A8_SRGB;
    case VK_FORMAT_B8G8R8A8_UNORM: return VK_FORMAT_B8G8R8A8_SRGB;
    default: return unorm;  // already SRGB
    }
}

// Dynamic rendering of the whole extent into one colour attachment and, unless null, a depth one.
void beginRenderingTo(VkCommandBuffer cmd, VkExtent2D extent, const VkRenderingAttachmentInfo& color,
                      const VkRenderingAttachmentInfo* depth) {
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, extent};
    info.layerCount = 1;
    info.colorAttachmentCount = 1;
    info.pColorAttachments = &color;
    info.pDepthAttachment = depth;
    vkCmdBeginRendering(cmd, &info);
}

// The post pass reads texel for pixel: nearest, clamped at the edges.
gpu::UniqueSampler makePostSampler(VkDevice device) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = info.minFilter = VK_FILTER_NEAREST;
    info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    return gpu::makeSampler(device, info);
}

std::optional<std::filesystem::path> pipelineCacheFile(const gpu::Device& device, const RendererConfig& config) {
    if (!config.pipelineCacheFolder) return std::nullopt;
    return *config.pipelineCacheFolder / gpu::pipelineCacheFileName(device.properties(), shaderHash(config));
}

shader::DrawPush pushFor(const scene::Draw& draw, bool twoSided, std::size_t index) {
    shader::DrawPush push{};
    push.drawIndex = uint32_t(index);
    push.model = draw.model;
    for (int c = 0; c < 3; ++c) push.normalMatrix[c] = glm::vec4(draw.normal[c], 0.0f);
    push.material = draw.material;
    push.twoSided = twoSided ? 1u : 0u;
    return push;
}

// Vertex-fed (render/vertex_fed.h) when nothing the fragment stage draws with reads the
// push constants or the material buffers: the built-in lean pairs over plain materials.
bool vertexFedConfig(const RendererConfig& c) {
    return c.plainMaterials && c.leanBuiltins && isBuiltinPair(c.shaders.vertex, c.shaders.fragment) &&
           !c.screenShader && !c.noScene && !c.instruments;
}

// Set 0's layout; vertex-fed, its storage buffers are the vertex stage's alone.
std::vector<gpu::Binding> frameSetBindings(bool vertexFed) {
    std::vector<gpu::Binding> bindings = descriptorBindings(kDescriptorSet);
    for (gpu::Binding& b : bindings)
        if (vertexFed && b.type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER) b.stages = VK_SHADER_STAGE_VERTEX_BIT;
    return bindings;
}

// What drawAll last set on the command buffer: each is set again only when a draw
// changes it (most draws change none), so the driver is not asked to revalidate state
// per draw.
struct BoundState {
    std::optional<ProgramKey> key;  // of the bound pipeline
    std::optional<VkDescriptorSet> maps;
    std::optional<VkFrontFace> front;
    std::optional<VkCullModeFlags> cull;

    void setWinding(VkCommandBuffer cmd, bool mirrored, bool twoSided) {
        // A mirrored model matrix (det < 0) reverses the winding on screen.
        const VkFrontFace f = mirrored ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE;
        const VkCullModeFlags c = twoSided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT;
        if (front != f) vkCmdSetFrontFace(cmd, f);
        if (cull != c) vkCmdSetCullMode(cmd, c);
        front = f;
        cull = c;
    }
};

}  // namespace

VkSampleCountFlagBits checkedSampleCount(const gpu::Device& device, uint32_t samples) {
    const VkPhysicalDeviceLimits& limits = device.properties().limits;
    const VkSampleCountFlags supported = limits.framebufferColorSampleCounts & limits.framebufferDepthSampleCounts;
    std::string list;
    for (uint32_t n = 1; n <= 64; n *= 2)
        if (supported & n) list += (list.empty() ? "" : ", ") + std::to_string(n);
    if (samples == 0 || (samples & (samples - 1)) != 0 || !(supported & samples))
        throw SampleCountError(samples, std::string("not supported by ") + device.properties().deviceName +
                                            " (supported: " + list + ")");
    return static_cast<VkSampleCountFlagBits>(samples);
}


Renderer::Renderer(const gpu::Device& device, const RendererConfig& config)
    : device_(device),
      extent_(config.extent),
      samples_(checkedSampleCount(device, config.samples)),
      encoding_(config.encoding),
      colorFormat_(targetFormat(config.colorFormat, config.encoding)),
      depthFormat_(chooseDepthFormat(device)),
      vertexFed_(vertexFedConfig(config)),
      pushStages_(vertexFed_ ? VkShaderStageFlags{VK_SHADER_STAGE_VERTEX_BIT} : kPushStages) {
    VkDevice vk = device.get();
    const std::vector<gpu::Binding> bindings = frameSetBindings(vertexFed_);
    setLayout_ = gpu::makeDescriptorSetLayout(vk, bindings);
    textureSetLayout_ = gpu::makeDescriptorSetLayout(vk, descriptorBindings(kTextureSet));
    userSetLayout_ = gpu::makeDescriptorSetLayout(vk, descriptorBindings(kUserSet));
    postSetLayout_ = gpu::makeDescriptorSetLayout(vk, descriptorBindings(kPostSet));
    const VkDescriptorSetLayout setLayout = setLayout_.get();
    static_assert(kDescriptorSet == 0 && kTextureSet == 1 && kUserSet == 2 && kPostSet == 3,
                  "the pipeline layout lists the sets in order");
    const std::array<VkDescriptorSetLayout, 4> setLayouts{setLayout, textureSetLayout_.get(), userSetLayout_.get(),
                                                          postSetLayout_.get()};
    const VkPushConstantRange push{pushStages_, 0, kPushSize};
    pipelineLayout_ = gpu::makePipelineLayout(vk, setLayouts, {&push, 1});

    pipelineCache_.emplace(device, pipelineCacheFile(device, config));
    const VkPipelineCache cache = pipelineCache_->get();
    programs_.emplace(vk, PipelineTarget{pipelineLayout_.get(), colorFormat_, depthFormat_, samples_, cache},
                      config.shaders, config.leanBuiltins, vertexFed_);

    descriptorPool_ = gpu::makeDescriptorPool(vk, bindings, config.framesInFlight);
    for (uint32_t i = 0; i < config.framesInFlight; ++i)
        slots_.push_back({gpu::Buffer(device, sizeof(shader::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT),
                          gpu::allocateDescriptorSet(vk, descriptorPool_.get(), setLayout)});
    user_.emplace(device, userSetLayout_.get(), config.framesInFlight);
    user_->set(config.user);

    noScene_ = config.noScene;
    if (noScene_ && !config.screenShader) throw std::logic_error("a renderer with no scene needs a screen shader");
    if (config.screenShader) screen_.emplace(vk, pipelineLayout_.get(), colorFormat_, *config.screenShader, cache);
    if (post()) {
        postSampler_ = makePostSampler(vk);
        const std::vector<gpu::Binding> post = descriptorBindings(kPostSet);
        postPool_ = gpu::makeDescriptorPool(vk, post, 1);
        postSet_ = gpu::allocateDescriptorSet(vk, postPool_.get(), postSetLayout_.get());
    }
    probe_ = gpu::Buffer(device, sizeof(shader::GpuProbe), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    if (config.instruments) instrumentPipelines_.emplace(vk, pipelineLayout_.get(), depthFormat_, cache);
    createTargets();
    if (noScene_) writeDescriptors();  // no setScene to write the frame's
}

void Renderer::createTargets() {
    constexpr VkImageUsageFlags colorUsage =
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    const std::string size = " (" + std::to_string(extent_.width) + " x " + std::to_string(extent_.height) + ")";
    color_ = gpu::allocateFor("the colour image" + size,
                              [&] { return gpu::Image(device_, {extent_, colorFormat_, colorUsage}); });
    msaa_ = samples_ == VK_SAMPLE_COUNT_1_BIT ? gpu::Image() : gpu::allocateFor("the multisampled colour image" + size, [&] {
        return gpu::Image(device_, {extent_, colorFormat_, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, samples_});
    });
    // A post pass samples the depth: the image itself, or with samples > 1 its resolve.
    const bool sampleDepth = post() && samples_ == VK_SAMPLE_COUNT_1_BIT;
    const VkImageUsageFlags depthUsage =
        VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | (sampleDepth ? VK_IMAGE_USAGE_SAMPLED_BIT : 0);
    depth_ = gpu::allocateFor("the depth image" + size, [&] {
        return gpu::Image(device_, {extent_, depthFormat_, depthUsage, samples_, VK_IMAGE_ASPECT_DEPTH_BIT});
    });
    if (instrumentPipelines_) createInstrumentTargets(size);
    if (!post()) return;
    lit_ = gpu::allocateFor("the lit image" + size, [&] {
        return gpu::Image(device_, {extent_, colorFormat_,
                                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT});
    });
    if (!sampleDepth)
        depthResolve_ = gpu::allocateFor("the resolved depth image" + size, [&] {
            return gpu::Image(device_, {extent_, depthFormat_,
                                        VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                                        VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_DEPTH_BIT});
        });
    writePostDescriptors();
}

void Renderer::writePostDescriptors() {
    gpu::writeImageDescriptor(device_.get(), postSet_, descriptorBinding(kPostColorBinding), lit_.view(),
                              postSampler_.get());
    gpu::writeImageDescriptor(device_.get(), postSet_, descriptorBinding(kPostDepthBinding), postDepth().view(),
                              postSampler_.get());
}

void Renderer::resize(VkExtent2D extent) {
    extent_ = extent;
    createTargets();
}

void Renderer::setScene(const scene::Scene& scene) {
    if (noScene_) return;  // the screen shader is the image
    if (vertexFed_ && !plainMaterials(scene))
        throw std::logic_error("a vertex-fed renderer was given a scene with maps or alpha (RendererConfig::plainMaterials)");
    scene_.reset();  // the device is idle between frames here; free the old buffers first
    textures_.reset();
    scene_.emplace(device_, scene);
    textures_.emplace(device_, scene, textureSetLayout_.get(), encoding_);
    background_ = scene.background;
    writeDescriptors();
}

void Renderer::writeDescriptors() {
    for (const Slot& slot : slots_) {
        gpu::writeBufferDescriptor(device_.get(), slot.set, descriptorBinding(kFrameBinding), slot.uniforms.get());
        gpu::writeBufferDescriptor(device_.get(), slot.set, descriptorBinding(kProbeBinding), probe_.get());
        // With no scene there are no materials: a screen shader may not read them.
        if (!scene_) continue;
        gpu::writeBufferDescriptor(device_.get(), slot.set, descriptorBinding(kMaterialsBinding),
                                   scene_->materials().get());
        gpu::writeBufferDescriptor(device_.get(), slot.set, descriptorBinding(kMaterialMapsBinding),
                                   scene_->materialMaps().get());
    }
}

// A part after the first loads what the parts before it drew; a part before the last
// stores what the next one loads, and only the last resolves.
void Renderer::beginRendering(VkCommandBuffer cmd, const glm::vec3& background, bool first, bool last) const {
    const bool resolve = samples_ != VK_SAMPLE_COUNT_1_BIT;
    const VkAttachmentLoadOp load = first ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = resolve ? msaa_.view() : sceneColorView();
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = load;
    color.storeOp = resolve && last ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
    color.clearValue.color = {{background.r, background.g, background.b, 1.0f}};
    if (resolve && last) {
        color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
        color.resolveImageView = sceneColorView();
        color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    }
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = depth_.view();
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = load;
    depth.storeOp = last && !post() ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
    depth.clearValue.depthStencil = {1.0f, 0};
    if (post() && resolve && last) {  // the post pass samples sample 0 of each pixel
        depth.resolveMode = VK_RESOLVE_MODE_SAMPLE_ZERO_BIT;
        depth.resolveImageView = depthResolve_.view();
        depth.resolveImageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    }

    beginRenderingTo(cmd, extent_, color, &depth);
}

void Renderer::setShaders(const ShaderCode& shaders) { programs_->setShaders(shaders); }

void Renderer::setScreenShader(const std::vector<uint32_t>& fragment) {
    if (!screen_) throw std::logic_error("Renderer::setScreenShader without a screen pass");
    screen_->setShader(fragment);
}

uint64_t Renderer::primitiveCount(const scene::DrawList& draws) const {
    if (noScene_) return 0;
    if (!scene_) throw std::logic_error("Renderer::primitiveCount before setScene");
    uint64_t count = 0;
    for (const scene::Draw& draw : draws) count += scene_->mesh(draw.mesh).primitiveCount();
    return count;
}

void Renderer::bindGeometry(VkCommandBuffer cmd) const {
    const VkViewport viewport{0.0f, 0.0f, float(extent_.width), float(extent_.height), 0.0f, 1.0f};
    const VkRect2D scissor = scissor_.value_or(VkRect2D{{0, 0}, extent_});
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    const VkBuffer vertices = scene_->vertices().get();
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &offset);
    vkCmdBindIndexBuffer(cmd, scene_->indices().get(), 0, VK_INDEX_TYPE_UINT32);
}

// Made at a frame's first part (and whenever the list is not the one it was made for),
// kept for the frame's later parts: a 100,000-box frame is drawn in 73 parts, and walking
// the whole list in each of them was most of our own recording time.
const Renderer::DrawSchedule& Renderer::scheduleFor(const scene::DrawList& draws, const shader::FrameUniforms& frame,
                                                    bool firstPart) {
    if (!firstPart && schedule_.draws == &draws && schedule_.order.size() == draws.size()) return schedule_;
    const auto blended = [&](const scene::Draw& d) { return scene_->material(d.material).alphaMode == ALPHA_BLEND; };
    const auto centre = [&](const scene::Draw& d) { return scene_->mesh(d.mesh).centre; };
    // With no blended material the order is the list's, found without a look-up per draw.
    schedule_.order = scene_->anyBlended() ? drawOrder(draws, blended, centre, frame.view) : listOrder(draws.size());
    schedule_.starts.assign(1, 0);
    schedule_.starts.reserve(draws.size() + 1);
    for (const std::size_t index : schedule_.order)
        schedule_.starts.push_back(schedule_.starts.back() + scene_->mesh(draws[index].mesh).primitiveCount());
    schedule_.draws = &draws;
    return schedule_;
}

void Renderer::drawAll(VkCommandBuffer cmd, uint32_t slot, const shader::FrameUniforms& frame,
                       const scene::DrawList& draws, FramePart part, DrawPass pass) {
    bindFrameSets(cmd, slot);
    bindGeometry(cmd);

    const ProgramKey frameKey = programKey(frame);
    BoundState bound;
    const DrawSchedule& schedule = scheduleFor(draws, frame, false);  // made by record() or recordProbe()
    // The first draw in drawing order that ends after the part's first primitive.
    std::size_t k = std::size_t(std::upper_bound(schedule.starts.begin() + 1, schedule.starts.end(), part.first) -
                                (schedule.starts.begin() + 1));
    for (; k < schedule.order.size() && schedule.starts[k] < part.end; ++k) {
        const std::size_t index = schedule.order[k];
        const scene::Draw& draw = draws[index];
        const MeshRange& mesh = scene_->mesh(draw.mesh);
        const uint64_t start = schedule.starts[k];
        const uint64_t from = std::max(start, part.first), to = std::min(schedule.starts[k + 1], part.end);
        if (from >= to || (pass.only && *pass.only != index)) continue;  // empty, or not the probed draw
        ProgramKey key = frameKey;
        key.maps = scene_->material(draw.material).maps;
        key.alphaMode = scene_->material(draw.material).alphaMode;
        key.colored = mesh.colored;
        key.primitive = mesh.primitive;
        if (bound.key != key) {  // the pipeline is looked up only when the key changes
            const VkPipeline pipeline = pass.instrument ? instrumentPipelines_->pipeline(*pass.instrument, key)
                                                        : programs_->pipeline(key);
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
            bound.key = key;
        }
        // Draws without maps share the neutral set: fewer binds, as before the maps.
        const VkDescriptorSet maps = textures_->set(key.maps ? std::optional(draw.material) : std::nullopt);
        if (bound.maps != maps) {
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_.get(), kTextureSet, 1, &maps,
                                    0, nullptr);
            bound.maps = maps;
        }
        bound.setWinding(cmd, draw.mirrored, mesh.twoSided);
        const shader::DrawPush push = pushFor(draw, mesh.twoSided, index);
        vkCmdPushConstants(cmd, pipelineLayout_.get(), pushStages_, 0, kPushSize, &push);
        const uint32_t n = mesh.perPrimitive;
        vkCmdDrawIndexed(cmd, uint32_t(n * (to - from)), 1, mesh.firstIndex + uint32_t(n * (from - start)),
                         mesh.vertexOffset, 0);
    }
}

// The first part may discard what the targets held (it clears): it waits only for
// earlier copies out of the colour target and earlier depth writes. A later part waits
// for the attachment writes of the part before it, submitted on its own.
void Renderer::prepareTargets(VkCommandBuffer cmd, bool first) const {
    const VkPipelineStageFlags2 attachmentStages = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    const VkAccessFlags2 attachmentAccess =
        VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
    const VkImageLayout colorLayout = first ? VK_IMAGE_LAYOUT_UNDEFINED : VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    if (!msaa_.get() || first)
        gpu::transition(cmd, sceneColorImage(), VK_IMAGE_ASPECT_COLOR_BIT,
                        {colorLayout, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                         first ? VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT : attachmentStages,
                         first ? VkAccessFlags2{0} : VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, attachmentStages,
                         first ? VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT : attachmentAccess});
    if (msaa_.get())
        gpu::transition(cmd, msaa_.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                        {colorLayout, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, attachmentStages,
                         VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, attachmentStages, attachmentAccess});
    const VkPipelineStageFlags2 depthStages =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    gpu::transition(cmd, depth_.get(), VK_IMAGE_ASPECT_DEPTH_BIT,
                    {first ? VK_IMAGE_LAYOUT_UNDEFINED : VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, depthStages,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, depthStages,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT});
    if (post() && msaa_.get() && first)  // written by the last part's resolve
        gpu::transition(cmd, depthResolve_.get(), VK_IMAGE_ASPECT_DEPTH_BIT,
                        {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                         VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0, depthStages | attachmentStages,
                         VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
}

void Renderer::bindFrameSets(VkCommandBuffer cmd, uint32_t slot) const {
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_.get(), kDescriptorSet, 1,
                            &slots_[slot].set, 0, nullptr);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_.get(), kUserSet, 1,
                            &userFrameSet_, 0, nullptr);
}

// The scene pass's colour and depth (or its resolve), written as attachments, become
// images the post pass samples.
void Renderer::readScenePass(VkCommandBuffer cmd) const {
    constexpr VkPipelineStageFlags2 written = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT |
                                              VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                                              VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    constexpr VkAccessFlags2 writes =
        VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    gpu::transition(cmd, lit_.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                    {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, written,
                     writes, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    gpu::transition(cmd, postDepth().get(), VK_IMAGE_ASPECT_DEPTH_BIT,
                    {VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, written,
                     writes, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
}

// The screen pass into color_: every pixel is written, so what it held is discarded.
void Renderer::drawScreen(VkCommandBuffer cmd, uint32_t slot) const {
    if (post()) readScenePass(cmd);
    gpu::transition(cmd, color_.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                    {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, 0, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = color_.view();
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    beginRenderingTo(cmd, extent_, color, nullptr);
    bindFrameSets(cmd, slot);
    if (post())
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_.get(), kPostSet, 1, &postSet_,
                                0, nullptr);
    screen_->record(cmd, extent_, scissor_.value_or(VkRect2D{{0, 0}, extent_}));
    vkCmdEndRendering(cmd);
}

void Renderer::record(VkCommandBuffer cmd, uint32_t slot, const scene::DrawList& draws,
                      const shader::FrameUniforms& frame, FramePart part) {
    if (!scene_ && !noScene_) throw std::logic_error("Renderer::record before setScene");
    const bool first = part.first == 0;
    const bool last = noScene_ || part.end >= scheduleFor(draws, frame, first).starts.back();
    if (first) {
        shader::FrameUniforms written = frame;
        written.resolution = glm::vec2(float(extent_.width), float(extent_.height));
        slots_.at(slot).uniforms.write(std::as_bytes(std::span(&written, 1)));
        userFrameSet_ = user_->prepare(slot);
    }

    if (!noScene_) {
        prepareTargets(cmd, first);
        beginRendering(cmd, background_, first, last);
        drawAll(cmd, slot, frame, draws, part);
        vkCmdEndRendering(cmd);
        if (instrumentPipelines_ && instrumentPass_) recordInstrumentPass(cmd, slot, frame, draws, part, first, last);
    }
    if (last && screen_) drawScreen(cmd, slot);

    if (last && !target_)  // recordInto's target stays an attachment
        gpu::transition(cmd, color_.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                        {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
}

}  // namespace vkphong::render
