#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "lighting.glsl"

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) flat in GpuMaterial material;
layout(location = 6) in vec3 gouraudColor;

layout(location = 0) out vec4 outColor;

void main() {
    vec3 I;
    if (INTERPOLATION == INTERPOLATION_GOURAUD) {
        I = gouraudColor;  // lit per vertex (phong.vert)
    } else {
        vec3 N = normalize(worldNormal);
        if (INTERPOLATION == INTERPOLATION_FLAT) {
            // The face's own normal: the screen-space derivatives of the position span
            // the triangle's plane. Turned to the side the vertex normals face.
            vec3 face = normalize(cross(dFdx(worldPosition), dFdy(worldPosition)));
            N = dot(face, N) < 0.0 ? -face : face;
        }
        vec3 V = normalize(frame.eye.xyz - worldPosition);
        I = illuminate(material, N, V);
    }
    // The UNORM target clamps to [0, 1]; no gamma curve is applied.
    outColor = vec4(I, 1.0);
}
