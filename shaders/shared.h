// The interface between host and shaders, defined once: included by C++ (src/render)
// and by GLSL (#include "shared.h"). Every struct uses 16-byte members (or smaller ones
// packed into one 16-byte row), so its std140/std430 layout equals the C++ layout; C++
// checks that with static_asserts.
// src/render/shader_interface_table.h lists the members and slots defined here, one row
// each, for the renderer's layouts and the shader check.
#ifndef VKPHONG_SHARED_H
#define VKPHONG_SHARED_H

#define VKPHONG_MAX_LIGHTS 8

// Shading modes: the lecture's iterations, in order; phong and blinn are both the
// diffuse line plus one specular term (docs/scene_format.md, "Shading").
#define SHADING_EMISSIVE 0u  // I = ke
#define SHADING_AMBIENT 1u   // I = ke + ka La
#define SHADING_DIFFUSE 2u   // I = ke + ka La + sum kd Ld max(0, L.N)
#define SHADING_PHONG 3u     // ... + sum ks Ld max(0, R.V)^n
#define SHADING_BLINN 4u     // ... + sum ks Ld max(0, N.H)^n

// Where the equation is evaluated.
#define INTERPOLATION_PHONG 0u    // per fragment, with the interpolated vertex normal
#define INTERPOLATION_GOURAUD 1u  // per vertex; the colour is interpolated
#define INTERPOLATION_FLAT 2u     // per fragment, with the face's own normal

// Which term the image shows (TERM_ALL: the whole equation of the shading mode).
#define TERM_ALL 0u
#define TERM_EMISSIVE 1u  // ke
#define TERM_AMBIENT 2u   // ka La
#define TERM_DIFFUSE 3u   // sum kd Ld max(0, L.N)
#define TERM_SPECULAR 4u  // sum ks Ld (R.V or N.H)^n

// Specialization constants: the light count, shading mode, interpolation, term, the
// draw's material maps and its alpha mode are compiled into each pipeline. llvmpipe runs
// a loop with a uniform trip count lane by lane, several times slower than the unrolled
// loop a constant count gives (docs/performance.md).
#define SPEC_LIGHT_COUNT 0
#define SPEC_SHADING_MODE 1
#define SPEC_INTERPOLATION 2
#define SPEC_TERM 3
// The maps the draw's material has, a bitmask of MAP_*; 0 for the rest: sampling costs
// llvmpipe a compiled sampler per pipeline (about 90 ms on the first frame), which
// untextured scenes need not pay. (Before the maps it was SPEC_TEXTURED, 0 or 1: a
// material with only a base colour texture is still 1.)
#define SPEC_MAPS 4
#define SPEC_TEXTURED SPEC_MAPS
#define MAP_BASE_COLOR 1u
#define MAP_EMISSIVE 2u
#define MAP_OCCLUSION 4u
#define MAP_NORMAL 8u
#define MAP_METALLIC_ROUGHNESS 16u
// The draw's material's alpha mode (glTF alphaMode): ignored, a cutoff (fragments
// below it discarded) or blended over what is behind (docs/scene_format.md, "Alpha").
#define SPEC_ALPHA_MODE 5
#define ALPHA_OPAQUE 0u
#define ALPHA_MASK 1u
#define ALPHA_BLEND 2u
// What the draw's mesh holds (scene::Mesh::primitive): points and lines have no normal
// and are lit by the unlit rule (unlit.glsl); the pipeline's topology follows it.
#define SPEC_PRIMITIVE 6
#define PRIMITIVE_TRIANGLES 0u
#define PRIMITIVE_LINES 1u
#define PRIMITIVE_POINTS 2u

// Descriptor bindings: set 0 for the frame and the materials, set 1 for the draw's
// material's maps (bound per draw; a shader need declare only those it samples). An
// absent map is a neutral 1x1 texel: white, or the flat normal (0.5, 0.5, 1).
#define BINDING_FRAME 0
#define BINDING_MATERIALS 1
#define BINDING_MATERIAL_MAPS 2
// The probe's record of one pixel (instruments, GpuProbe), written only by the probe
// variant of phong.frag (-DPROBE=1).
#define BINDING_PROBE 3
#define SET_TEXTURE 1
#define BINDING_BASE_COLOR_TEXTURE 0
#define BINDING_EMISSIVE_TEXTURE 1
#define BINDING_OCCLUSION_TEXTURE 2
#define BINDING_NORMAL_TEXTURE 3
#define BINDING_METALLIC_ROUGHNESS_TEXTURE 4

// The shader playground's sets (docs/cli.md, "Shader playground"): set 2 is the user's,
// its Params block at binding 0 and `--texture` images at bindings 1 and up; set 3 is
// the post pass's input, the lit image and its depth.
#define SET_USER 2
#define BINDING_PARAMS 0
#define BINDING_FIRST_USER_TEXTURE 1
#define VKPHONG_MAX_USER_TEXTURES 8
#define VKPHONG_MAX_PARAMS_BYTES 256
#define SET_POST 3
#define BINDING_POST_COLOR 0
#define BINDING_POST_DEPTH 1

// Vertex input locations.
#define LOCATION_POSITION 0
#define LOCATION_NORMAL 1
#define LOCATION_TEXCOORD 2
#define LOCATION_COLOR 3
#define LOCATION_TANGENT 4
#define LOCATION_TEXCOORD1 5

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
namespace vkphong::shader {
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using mat4 = glm::mat4;
using vec2 = glm::vec2;
using uint = std::uint32_t;
#endif

// A light in world space, as OpenGL keeps it (GL 2.1, section 2.14.1): toLight.w = 0
// for a directional light (xyz: the unit vector towards it), 1 for a point or spot
// light (xyz: its position).
struct GpuLight {
    vec4 toLight;      // xyz: direction towards the light (w = 0) or its position (w = 1)
    vec4 intensity;    // rgb: Ld; a: the spot exponent
    vec4 spot;         // xyz: the unit direction D the spot points along; w: cos(cutoff),
                       // -2 where there is no cone (cutoff 180, point and directional lights)
    vec4 attenuation;  // xyz: k0, k1, k2 (att = 1 / (k0 + k1 d + k2 d^2)); (1, 0, 0) for none
};

struct GpuMaterial {
    vec4 ke;
    vec4 ka;  // a: 1 when ka follows kd, so the texel and vertex colour modulate it too
    vec4 kd;
    vec4 ks;  // rgb: ks, a: shininess n (the specular terms)
};

// How a material map is sampled: at the uv of its texCoord set through its
// KHR_texture_transform, u' = dot(u.xyz, (uv, 1)) and v' = dot(v.xyz, (uv, 1)).
struct GpuTextureMap {
    vec4 u;  // xyz: uvTransform's first row; w: texCoord (0: TEXCOORD_0, 1: TEXCOORD_1)
    vec4 v;  // xyz: uvTransform's second row; w: strength (normal scale, occlusion strength)
};

// What a material's maps need besides GpuMaterial (which stays four rows: phong.vert
// passes it as a flat varying), by the same index.
struct GpuMaterialMaps {
    GpuTextureMap baseColor;
    GpuTextureMap emissive;
    GpuTextureMap occlusion;
    GpuTextureMap normal;
    GpuTextureMap metallicRoughness;
    vec4 base;     // rgb: baseColorFactor's rgb (for the metallic-roughness map); a: alpha
    vec4 factors;  // x: metallic, y: roughness (factors of the texel's B and G); z: alphaCutoff
};

struct FrameUniforms {
    mat4 view;
    mat4 projection;
    vec4 eye;       // the eye as a homogeneous point (world): w 1, xyz the camera position;
                    // w 0 (orthographic), xyz the unit vector towards the eye along the view
                    // axis. V at P is normalize(eye.xyz - eye.w * P) in both cases.
    vec4 ambient;   // rgb: La
    uvec4 counts;   // x: lights, y: shading mode, z: interpolation, w: term; each also a
                    // specialization constant (SPEC_*), so every pipeline has them fixed
    GpuLight lights[VKPHONG_MAX_LIGHTS];
    // The playground's clock (one 16-byte row, as std140 lays it out), then the mouse.
    float time;       // seconds: --time, the batch frame's time, the viewer's clock
    uint frame;       // the frame's index: 0 for one capture, the batch's frame number
    vec2 resolution;  // the image's size in pixels
    vec4 mouse;       // xy: the cursor in pixels, 0,0 top left; z: 1 while the left button
                      // is down; all 0 headless
};

// What the probe pipeline writes for the probed pixel (docs/instruments.md): the host sets
// `target`, the fragment of that draw at that depth fills the rest. The terms are each
// light's after attenuation and spot; a term the shading mode or --term leaves out stays 0.
struct GpuProbe {
    uvec4 target;    // x: the draw index + 1 to report, y: the eye depth's bits the
                     // instrument pass found there; z (written): 1 once a fragment matched
    vec4 position;   // xyz: P, world space
    vec4 normal;     // xyz: N as lit (normal map applied, turned to the eye if two-sided)
    vec4 ke;         // rgb: ke
    vec4 ambient;    // rgb: ka La
    vec4 diffuse[VKPHONG_MAX_LIGHTS];   // rgb: kd Ld max(0, L.N), Ld after att and spot
    vec4 specular[VKPHONG_MAX_LIGHTS];  // rgb: the specular term of the mode
    vec4 sum;        // rgb: I before the target clamps it
};

#ifdef __cplusplus
// Per-draw push constants. GLSL declares the same block below; mat3 columns are
// vec4-aligned in std430, hence three vec4 here. lavapipe offers exactly 128 bytes.
struct DrawPush {
    mat4 model;
    vec4 normalMatrix[3];  // columns of inverse(transpose(mat3(model)))
    std::uint32_t material;
    std::uint32_t twoSided;  // 1: lit on the side facing the eye (N flipped where N.V < 0)
    std::uint32_t drawIndex;  // the draw's index in its DrawList: the instruments' draw identity
    std::uint32_t pad;
};
static_assert(sizeof(DrawPush) <= 128, "push constants must fit lavapipe's 128 bytes");
static_assert(offsetof(DrawPush, normalMatrix) == 64);
static_assert(offsetof(DrawPush, material) == 112);
static_assert(offsetof(DrawPush, twoSided) == 116);
static_assert(offsetof(DrawPush, drawIndex) == 120);
static_assert(sizeof(GpuProbe) == 16 * (6 + 2 * VKPHONG_MAX_LIGHTS));
static_assert(sizeof(GpuLight) == 64);
static_assert(sizeof(GpuMaterial) == 64);
static_assert(sizeof(GpuTextureMap) == 32);
static_assert(sizeof(GpuMaterialMaps) == 192);
static_assert(offsetof(FrameUniforms, counts) == 160);
static_assert(offsetof(FrameUniforms, lights) == 176);
static_assert(offsetof(FrameUniforms, time) == 176 + 64 * VKPHONG_MAX_LIGHTS);
static_assert(offsetof(FrameUniforms, resolution) == offsetof(FrameUniforms, time) + 8);
static_assert(offsetof(FrameUniforms, mouse) == offsetof(FrameUniforms, time) + 16);
static_assert(sizeof(FrameUniforms) == 176 + 64 * VKPHONG_MAX_LIGHTS + 32);
}  // namespace vkphong::shader
#else
// A vertex-fed fragment shader (varyings.glsl's VERTEX_FED) defines VKPHONG_NO_DRAW_DATA:
// it declares neither the push constants nor the material buffers, so a read of them is
// a compile error rather than a per-draw cost.
#if !defined(VKPHONG_NO_DRAW_DATA)
layout(push_constant, std430) uniform DrawPush {
    layout(offset = 0) mat4 model;
    layout(offset = 64) mat3 normalMatrix;
    layout(offset = 112) uint material;
    layout(offset = 116) uint twoSided;
    layout(offset = 120) uint drawIndex;
} draw;
#endif

layout(constant_id = SPEC_LIGHT_COUNT) const uint LIGHT_COUNT = 1u;
layout(constant_id = SPEC_SHADING_MODE) const uint SHADING_MODE = SHADING_DIFFUSE;
layout(constant_id = SPEC_INTERPOLATION) const uint INTERPOLATION = INTERPOLATION_PHONG;
layout(constant_id = SPEC_TERM) const uint TERM = TERM_ALL;
layout(constant_id = SPEC_MAPS) const uint MAPS = MAP_BASE_COLOR;
layout(constant_id = SPEC_ALPHA_MODE) const uint ALPHA_MODE = ALPHA_OPAQUE;
// The constant's meaning before the other maps: 1 with a base colour texture.
#define TEXTURED (MAPS & MAP_BASE_COLOR)
layout(constant_id = SPEC_PRIMITIVE) const uint PRIMITIVE = PRIMITIVE_TRIANGLES;

layout(set = 0, binding = BINDING_FRAME, std140) uniform Frame {
    FrameUniforms frame;
};

#if !defined(VKPHONG_NO_DRAW_DATA)
layout(set = 0, binding = BINDING_MATERIALS, std430) readonly buffer Materials {
    GpuMaterial materials[];
};

layout(set = 0, binding = BINDING_MATERIAL_MAPS, std430) readonly buffer MaterialMaps {
    GpuMaterialMaps materialMaps[];
};
#endif

#if defined(PROBE) && PROBE
layout(set = 0, binding = BINDING_PROBE, std430) buffer Probe {
    GpuProbe probe;
};
#endif

// The material's maps: a neutral texel where it has none. Colour images (base colour,
// emissive) sampled as their format says (sRGB-decoded or as stored); data maps as stored.
layout(set = SET_TEXTURE, binding = BINDING_BASE_COLOR_TEXTURE) uniform sampler2D baseColorTexture;
layout(set = SET_TEXTURE, binding = BINDING_EMISSIVE_TEXTURE) uniform sampler2D emissiveTexture;
layout(set = SET_TEXTURE, binding = BINDING_OCCLUSION_TEXTURE) uniform sampler2D occlusionTexture;
layout(set = SET_TEXTURE, binding = BINDING_NORMAL_TEXTURE) uniform sampler2D normalTexture;
layout(set = SET_TEXTURE, binding = BINDING_METALLIC_ROUGHNESS_TEXTURE) uniform sampler2D metallicRoughnessTexture;
#endif

#endif
