// The shader-host interface described once: one row per push-constant member,
// descriptor binding and vertex attribute the host provides, plus the colour output.
#pragma once

// From these rows come the renderer's descriptor set layout, push range and vertex
// layout, the shader check's expectations (hostInterface()), and the table in
// docs/shaders.md (a test compares the two row for row). shared.h keeps what GLSL
// must see too: the slot numbers (BINDING_*, LOCATION_*) and the struct layouts,
// whose sizes and offsets the rows take from the C++ structs. Adding an attribute or a
// binding is a row here (and its slot in shared.h, its row in the doc).

#include "shared.h"

#include "gpu/descriptors.h"
#include "gpu/pipeline.h"
#include "glsl/shader_interface.h"
#include "scene/mesh.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace vkphong::render {

// A member of the push-constant block (shared.h's DrawPush).
struct PushMemberRow {
    std::string_view name;  // as GLSL declares it
    uint32_t offset;        // in shader::DrawPush, which is the std430 layout
    std::string_view type;  // GLSL spelling, what a shader's member must be
    std::string_view what;
};

// A descriptor binding.
struct BindingRow {
    std::string_view name;  // the GLSL block (or, for an image or sampler, variable) name
    uint32_t set;
    uint32_t binding;
    glsl::DescriptorType type;
    // Uniform buffer: the block's bytes, the most a shader's block may declare. Storage
    // buffer: the stride of its one runtime-sized array, named `array`.
    uint32_t size;
    std::string_view array;
    VkShaderStageFlags stages;
    std::string_view what;
    uint32_t bindings = 1;  // the row covers bindings [binding, binding + bindings), alike
};

// A vertex attribute: a member of scene::Vertex, read at `location`.
struct AttributeRow {
    std::string_view name;
    uint32_t location;
    std::string_view type;  // GLSL; a shader may read any float vector there
    VkFormat format;        // how scene::Vertex stores it
    uint32_t offset;        // in scene::Vertex
    std::string_view what;
};

// A fragment output the host has an attachment for.
struct OutputRow {
    std::string_view name;
    uint32_t location;
    std::string_view type;
    std::string_view what;
};

// Both built-in shaders read the push constants, the frame and the materials.
inline constexpr VkShaderStageFlags kAllStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

inline constexpr std::string_view kPushBlock = "DrawPush";
inline constexpr uint32_t kPushSize = sizeof(shader::DrawPush);  // the range pushed, padding included
inline constexpr VkShaderStageFlags kPushStages = kAllStages;
inline constexpr std::array kPushMembers{
    PushMemberRow{"model", offsetof(shader::DrawPush, model), "mat4", "object to world"},
    PushMemberRow{"normalMatrix", offsetof(shader::DrawPush, normalMatrix), "mat3",
                  "inverse(transpose(mat3(model))), from the CPU"},
    PushMemberRow{"material", offsetof(shader::DrawPush, material), "uint", "index into materials[]"},
    PushMemberRow{"twoSided", offsetof(shader::DrawPush, twoSided), "uint",
                  "1: drawn from both sides and lit on the side facing the eye"},
    PushMemberRow{"drawIndex", offsetof(shader::DrawPush, drawIndex), "uint",
                  "the draw's index in its draw list (the instruments' draw identity)"},
};

inline constexpr uint32_t kDescriptorSet = 0;  // frame and materials: bound once per frame
inline constexpr uint32_t kTextureSet = SET_TEXTURE;  // the material's maps: bound per draw
inline constexpr BindingRow kFrameBinding{
    "Frame", kDescriptorSet, BINDING_FRAME, glsl::DescriptorType::UniformBuffer, sizeof(shader::FrameUniforms), {}, kAllStages,
    "FrameUniforms: view, projection, eye, La, counts, lights, time, frame, resolution, mouse"};
inline constexpr BindingRow kMaterialsBinding{
    "Materials", kDescriptorSet, BINDING_MATERIALS, glsl::DescriptorType::StorageBuffer, sizeof(shader::GpuMaterial), "materials",
    kAllStages, "GpuMaterial: ke, ka, kd, ks (a: shininess)"};
inline constexpr BindingRow kMaterialMapsBinding{
    "MaterialMaps", kDescriptorSet, BINDING_MATERIAL_MAPS, glsl::DescriptorType::StorageBuffer,
    sizeof(shader::GpuMaterialMaps), "materialMaps", kAllStages,
    "GpuMaterialMaps: each map's texCoord, uv transform and strength; base colour factor, alpha, metallic, roughness, cutoff"};
// The instruments' own binding: in set 0's layout, but not a part of the interface a
// shader may declare (only the probe variant of phong.frag writes it).
inline constexpr BindingRow kProbeBinding{
    "Probe", kDescriptorSet, BINDING_PROBE, glsl::DescriptorType::StorageBuffer, sizeof(shader::GpuProbe), {},
    VK_SHADER_STAGE_FRAGMENT_BIT, "GpuProbe: one pixel's terms, written by the probe (docs/instruments.md)"};
// The material's maps, one combined image sampler each (render/scene_textures.h).
constexpr BindingRow mapBinding(std::string_view name, uint32_t binding, std::string_view what) {
    return {name, kTextureSet, binding, glsl::DescriptorType::CombinedImageSampler, 0, {}, VK_SHADER_STAGE_FRAGMENT_BIT,
            what};
}
inline constexpr BindingRow kTextureBinding = mapBinding(
    "baseColorTexture", BINDING_BASE_COLOR_TEXTURE, "sampler2D: the base colour map (scales kd, alpha); white where it has none");
inline constexpr BindingRow kEmissiveTextureBinding = mapBinding(
    "emissiveTexture", BINDING_EMISSIVE_TEXTURE, "sampler2D: the emissive map (scales ke); white where it has none");
inline constexpr BindingRow kOcclusionTextureBinding = mapBinding(
    "occlusionTexture", BINDING_OCCLUSION_TEXTURE, "sampler2D: the occlusion map (r scales ka La); white where it has none");
inline constexpr BindingRow kNormalTextureBinding = mapBinding(
    "normalTexture", BINDING_NORMAL_TEXTURE, "sampler2D: the tangent-space normal map; (0.5, 0.5, 1) where it has none");
inline constexpr BindingRow kMetallicRoughnessTextureBinding =
    mapBinding("metallicRoughnessTexture", BINDING_METALLIC_ROUGHNESS_TEXTURE,
               "sampler2D: G roughness, B metallic (kd, ks, n); white where it has none");
inline constexpr std::array kMapBindings{kTextureBinding, kEmissiveTextureBinding, kOcclusionTextureBinding,
                                         kNormalTextureBinding, kMetallicRoughnessTextureBinding};
inline constexpr std::array kBindings{kFrameBinding,           kMaterialsBinding,     kMaterialMapsBinding,
                                      kTextureBinding,         kEmissiveTextureBinding, kOcclusionTextureBinding,
                                      kNormalTextureBinding,   kMetallicRoughnessTextureBinding};

// The shader playground's (docs/cli.md, "Shader playground"): the user's set, which a
// custom shader may declare, and the post pass's input, which only a --post shader reads.
inline constexpr uint32_t kUserSet = SET_USER;
inline constexpr uint32_t kPostSet = SET_POST;
inline constexpr BindingRow kParamsBinding{
    "Params", kUserSet, BINDING_PARAMS, glsl::DescriptorType::UniformBuffer, VKPHONG_MAX_PARAMS_BYTES, {}, kAllStages,
    "the shader's own uniforms: float, int, vec2/3/4 members (--uniform, the viewer's sliders)"};
inline constexpr BindingRow kUserTexturesBinding{
    "(the shader's name)", kUserSet, BINDING_FIRST_USER_TEXTURE, glsl::DescriptorType::CombinedImageSampler, 0, {},
    kAllStages, "sampler2D NAME bound by --texture NAME=FILE.png", VKPHONG_MAX_USER_TEXTURES};
inline constexpr BindingRow kPostColorBinding{
    "postColor", kPostSet, BINDING_POST_COLOR, glsl::DescriptorType::CombinedImageSampler, 0, {},
    VK_SHADER_STAGE_FRAGMENT_BIT, "sampler2D: the lit image (--post only)"};
inline constexpr BindingRow kPostDepthBinding{
    "postDepth", kPostSet, BINDING_POST_DEPTH, glsl::DescriptorType::CombinedImageSampler, 0, {},
    VK_SHADER_STAGE_FRAGMENT_BIT, "sampler2D: its window depth, 0 near to 1 far and background (--post only)"};
inline constexpr std::array kPlaygroundBindings{kParamsBinding, kUserTexturesBinding, kPostColorBinding,
                                                kPostDepthBinding};

inline constexpr uint32_t kVertexStride = sizeof(scene::Vertex);
inline constexpr std::array kAttributes{
    AttributeRow{"position", LOCATION_POSITION, "vec3", VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, position),
                 "object space"},
    AttributeRow{"normal", LOCATION_NORMAL, "vec3", VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, normal),
                 "object space, unit length"},
    AttributeRow{"texcoord", LOCATION_TEXCOORD, "vec2", VK_FORMAT_R32G32_SFLOAT, offsetof(scene::Vertex, uv),
                 "TEXCOORD_0: (0, 0) is the image's top-left corner"},
    AttributeRow{"color", LOCATION_COLOR, "vec4", VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(scene::Vertex, color),
                 "vertex colour, linear RGBA (white where the model has none): rgb multiplies kd, a the alpha"},
    AttributeRow{"tangent", LOCATION_TANGENT, "vec4", VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(scene::Vertex, tangent),
                 "TANGENT: xyz along +u, w the bitangent's sign; all 0 where the model has none"},
    AttributeRow{"texcoord1", LOCATION_TEXCOORD1, "vec2", VK_FORMAT_R32G32_SFLOAT, offsetof(scene::Vertex, uv1),
                 "TEXCOORD_1, for a map whose texCoord is 1"},
};

inline constexpr OutputRow kColorOutput{"color", 0, "vec4", "the colour attachment, 8-bit UNORM, must be written"};

// The rows as the renderer's Vulkan objects want them.
gpu::Binding descriptorBinding(const BindingRow& row, uint32_t index = 0);  // the row's binding + index
std::vector<gpu::Binding> descriptorBindings(uint32_t set);  // the rows of `set` (both tables): its layout
// The attributes at `locations` (every row when none): what a vertex shader reads.
gpu::VertexLayout vertexLayout(const std::optional<std::vector<uint32_t>>& locations = std::nullopt);

// The rows as the shader check's expectations (glsl::checkInterface): both tables.
const glsl::ShaderInterface& hostInterface();

}  // namespace vkphong::render
