#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "lighting.glsl"

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) flat in GpuMaterial material;
layout(location = 6) in vec3 gouraudColor;
layout(location = 7) in vec2 texcoord;
layout(location = 8) in vec3 gouraudTextured;

layout(location = 0) out vec4 outColor;

void main() {
    // Linear: sRGB images decode here. TEXTURED is a constant: untextured pipelines do
    // not sample at all.
    vec3 texel = TEXTURED != 0u ? texture(baseColorTexture, texcoord).rgb : vec3(1.0);
    vec3 I;
    if (INTERPOLATION == INTERPOLATION_GOURAUD) {
        // Lit per vertex (phong.vert); the texel scales the kd part, which the vertex
        // computed with a white texel: exact while no vertex value was clamped.
        I = gouraudColor + gouraudTextured * (texel - 1.0);
    } else {
        vec3 V = viewVector(worldPosition);
        vec3 N = normalize(worldNormal);
        if (INTERPOLATION == INTERPOLATION_FLAT) {
            // The face's own normal: the screen-space derivatives of the position span
            // the triangle's plane. Turned to the side the vertex normals face.
            vec3 face = normalize(cross(dFdx(worldPosition), dFdy(worldPosition)));
            N = dot(face, N) < 0.0 ? -face : face;
        }
        if (draw.twoSided != 0u) N = facingEye(N, V);
        I = illuminate(withTexel(material, texel), worldPosition, N, V);
    }
    // The UNORM target clamps to [0, 1]; no gamma curve is applied.
    outColor = vec4(I, 1.0);
}
