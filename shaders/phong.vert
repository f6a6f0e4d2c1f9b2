#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "lighting.glsl"
#include "unlit.glsl"
#include "varyings.glsl"

layout(location = LOCATION_POSITION) in vec3 inPosition;
layout(location = LOCATION_NORMAL) in vec3 inNormal;
layout(location = LOCATION_TEXCOORD) in vec2 inTexcoord;
layout(location = LOCATION_COLOR) in vec4 inColor;
layout(location = LOCATION_TANGENT) in vec4 inTangent;
layout(location = LOCATION_TEXCOORD1) in vec2 inTexcoord1;

#if VARY_LIT
layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
// The material is the same for the whole draw: fetched once per vertex here rather than
// once per fragment (on a CPU rasteriser, per-fragment buffer loads dominate). The
// vertex colour is not in it: that is interpolated (vertexColor).
#if VARY_MATERIAL
layout(location = 2) flat out GpuMaterial material;  // locations 2..5
#endif
#endif
#if VARY_GOURAUD
// Gouraud: the equation evaluated here, per vertex, and interpolated across the face.
// Zero in the other interpolation modes (INTERPOLATION is a constant: no work).
layout(location = 6) out vec3 gouraudColor;
#endif
#if VARY_TEXCOORD
layout(location = 7) out vec2 texcoord;
layout(location = 10) out vec2 texcoord1;
#endif
#if VARY_GOURAUD && VARY_TEXCOORD
// Gouraud: the part of gouraudColor that kd (and ka following it) contribute, which the
// fragment's texel modulates (phong.frag).
layout(location = 8) out vec3 gouraudTextured;
#endif
#if VARY_COLOR
// RGBA, interpolated across the face as glTF and OBJ mean it: rgb scales kd (and ka
// following it), a the alpha.
layout(location = 9) out vec4 vertexColor;
#endif
#if VARY_LIT && VERTEX_FED
layout(location = 12) flat out uint drawTwoSided;  // the fragment shader reads no push constant
#endif
#if VARY_LIT && VARY_TEXCOORD
// The world tangent (xyz) and the bitangent's sign (w), mirrored models included; all 0
// where the mesh has none and its UVs give none (the normal map then leaves N as it is).
layout(location = 11) out vec4 worldTangent;
#endif

void main() {
    vec4 world = draw.model * vec4(inPosition, 1.0);
    // The normal matrix is the inverse transpose of the model matrix's 3x3 part,
    // computed on the CPU, so non-uniform and negative scales keep N perpendicular.
    vec3 normal = draw.normalMatrix * inNormal;
#if VARY_LIT
    worldPosition = world.xyz;
    worldNormal = normal;
#if VARY_MATERIAL
    material = materials[draw.material];
#endif
#if VERTEX_FED
    drawTwoSided = draw.twoSided;
#endif
#endif
#if VARY_TEXCOORD
    texcoord = inTexcoord;
    texcoord1 = inTexcoord1;
#endif
#if VARY_COLOR
    vertexColor = inColor;
#endif
#if VARY_LIT && VARY_TEXCOORD
    // A tangent is a direction in the surface: it moves with the model matrix. A mirror
    // (det < 0) reverses the handedness cross(N, T) gives, so the sign turns with it.
    mat3 model3 = mat3(draw.model);
    worldTangent = vec4(model3 * inTangent.xyz, determinant(model3) < 0.0 ? -inTangent.w : inTangent.w);
#endif
#if VARY_GOURAUD
    gouraudColor = vec3(0.0);
#if VARY_TEXCOORD
    gouraudTextured = vec3(0.0);
#endif
    if (INTERPOLATION == INTERPOLATION_GOURAUD) {
        GpuMaterial m = withColor(materials[draw.material], inColor.rgb);
        vec3 N = normalize(normal);
        vec3 V = viewVector(world.xyz);
        if (draw.twoSided != 0u) N = facingEye(N, V);
        // Clamped per vertex, as OpenGL's fixed-function lighting does before smoothing.
        bool unlit = PRIMITIVE != PRIMITIVE_TRIANGLES;  // points, lines: no normal (unlit.glsl)
        gouraudColor = clamp(unlit ? unlitLight(m) : illuminate(m, world.xyz, N, V), 0.0, 1.0);
#if VARY_TEXCOORD
        GpuMaterial part = texturedPart(m);
        gouraudTextured = clamp(unlit ? unlitLight(part) : illuminate(part, world.xyz, N, V), 0.0, 1.0);
#endif
    }
#endif
    gl_Position = frame.projection * frame.view * world;
    gl_PointSize = 1.0;  // read only when the draw is of points: one pixel each
}
