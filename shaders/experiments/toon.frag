// Toon shading: the diffuse term quantised into bands, so the cosine falloff of
// kd Ld max(0, L.N) turns into flat steps (cel shading).
#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "lighting.glsl"

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) flat in GpuMaterial material;

layout(location = 0) out vec4 outColor;

const float kBands = 4.0;

void main() {
    vec3 N = normalize(worldNormal);
    vec3 I = emissive(material) + ambient(material, frame.ambient.rgb);
    for (uint i = 0u; i < LIGHT_COUNT; ++i) {
        GpuLight light = frame.lights[i];
        vec3 L;
        float factor = lightAt(light, worldPosition, L);  // att * spot; 1 for a directional light
        float NdotL = max(0.0, dot(L, N));
        float banded = ceil(NdotL * kBands) / kBands;  // 0, 1/4, 2/4, 3/4, 1
        I += material.kd.rgb * light.intensity.rgb * factor * banded;
    }
    outColor = vec4(I, 1.0);
}
