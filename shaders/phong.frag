#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "lighting.glsl"
#include "unlit.glsl"
#include "varyings.glsl"

#if VARY_LIT
layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
#if VARY_MATERIAL
layout(location = 2) flat in GpuMaterial material;
#else
layout(location = 2) flat in vec3 vertexColor;
#endif
#endif
#if VARY_GOURAUD
layout(location = 6) in vec3 gouraudColor;
#endif
#if VARY_TEXCOORD
layout(location = 7) in vec2 texcoord;
#endif
#if VARY_GOURAUD && VARY_TEXCOORD
layout(location = 8) in vec3 gouraudTextured;
#endif

layout(location = 0) out vec4 outColor;

// Lit per vertex (phong.vert); the texel scales the kd part, which the vertex computed
// with a white texel: exact while no vertex value was clamped.
vec3 gouraudLight(vec3 texel) {
#if VARY_GOURAUD && VARY_TEXCOORD
    return gouraudColor + gouraudTextured * (texel - 1.0);
#elif VARY_GOURAUD
    return gouraudColor;  // untextured: texel - 1.0 is zero
#else
    return vec3(0.0);  // a lean variant for the other modes: never reached
#endif
}

vec3 fragmentLight(vec3 texel) {
#if VARY_LIT
    vec3 V = viewVector(worldPosition);
    vec3 N = normalize(worldNormal);
    if (INTERPOLATION == INTERPOLATION_FLAT) {
        // The face's own normal: the screen-space derivatives of the position span
        // the triangle's plane. Turned to the side the vertex normals face.
        vec3 face = normalize(cross(dFdx(worldPosition), dFdy(worldPosition)));
        N = dot(face, N) < 0.0 ? -face : face;
    }
    if (draw.twoSided != 0u) N = facingEye(N, V);
#if !VARY_MATERIAL
    // The same product phong.vert forms, of the provoking vertex's colour.
    GpuMaterial material = withColor(materials[draw.material], vertexColor);
#endif
    if (PRIMITIVE != PRIMITIVE_TRIANGLES) return unlitLight(withTexel(material, texel));
    return illuminate(withTexel(material, texel), worldPosition, N, V);
#else
    return vec3(0.0);  // a lean Gouraud variant: never reached
#endif
}

void main() {
    // Linear: sRGB images decode here. TEXTURED is a constant: untextured pipelines do
    // not sample at all.
#if VARY_TEXCOORD
    vec3 texel = TEXTURED != 0u ? texture(baseColorTexture, texcoord).rgb : vec3(1.0);
#else
    vec3 texel = vec3(1.0);
#endif
    vec3 I = INTERPOLATION == INTERPOLATION_GOURAUD ? gouraudLight(texel) : fragmentLight(texel);
    // The UNORM target clamps to [0, 1]; no gamma curve is applied.
    outColor = vec4(I, 1.0);
}
