#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "lighting.glsl"

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) flat in GpuMaterial material;

layout(location = 0) out vec4 outColor;

void main() {
    vec3 N = normalize(worldNormal);
    // The UNORM target clamps to [0, 1]; no gamma curve is applied.
    outColor = vec4(illuminate(material, N), 1.0);
}
