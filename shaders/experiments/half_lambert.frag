// Lambert (left half of the image) against half-Lambert (right half): Lambert's
// max(0, L.N) is black on every face turned away from the light; half-Lambert's
// (0.5 L.N + 0.5)^2 (Valve's trick) wraps the light around so the dark side keeps shape.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "lighting.glsl"

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) flat in GpuMaterial material;

layout(location = 0) out vec4 outColor;

float halfLambert(vec3 L, vec3 N) {
    float wrapped = 0.5 * dot(L, N) + 0.5;
    return wrapped * wrapped;
}

void main() {
    vec3 N = normalize(worldNormal);
    vec4 clip = frame.projection * frame.view * vec4(worldPosition, 1.0);
    bool right = clip.x / clip.w > 0.0;
    vec3 I = emissive(material) + ambient(material, frame.ambient.rgb);
    for (uint i = 0u; i < LIGHT_COUNT; ++i) {
        GpuLight light = frame.lights[i];
        vec3 L;
        float factor = lightAt(light, worldPosition, L);  // att * spot; 1 for a directional light
        float shade = right ? halfLambert(L, N) : max(0.0, dot(L, N));
        I += material.kd.rgb * light.intensity.rgb * factor * shade;
    }
    outColor = vec4(I, 1.0);
}
