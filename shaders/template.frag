// A fragment shader to start from (docs/shaders.md): the lecture's diffuse line,
//     I = ke + ka La + sum over lights of kd Ld max(0, L.N)
// written out with lighting.glsl's term functions. It draws what `--shading diffuse`
// draws with the built-in shaders; change it and run `vkphong shader check` on it.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "lighting.glsl"

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) flat in GpuMaterial material;
layout(location = 7) in vec2 texcoord;
layout(location = 9) in vec4 vertexColor;

layout(location = 0) out vec4 outColor;

void main() {
    vec3 N = normalize(worldNormal);  // interpolation shortens it
    vec3 V = viewVector(worldPosition);
    if (draw.twoSided != 0u) N = facingEye(N, V);  // a mesh drawn from both sides
    // The texel scales kd (TEXTURED, a specialization constant, is 0 for a material
    // without a texture; sampling its white texture would give the same).
    vec3 texel = TEXTURED != 0u ? texture(baseColorTexture, texcoord).rgb : vec3(1.0);
    // The vertex colour and the texel scale kd (and ka where it follows kd).
    GpuMaterial m = withTexel(withColor(material, vertexColor.rgb), texel);
    vec3 I = emissive(m) + ambient(m, frame.ambient.rgb);
    // LIGHT_COUNT is a specialization constant: the scene's light count.
    for (uint i = 0u; i < LIGHT_COUNT; ++i) {
        GpuLight light = frame.lights[i];
        vec3 L;  // towards the light; lightAt gives a point or spot light's att * spot
        float factor = lightAt(light, worldPosition, L);
        I += diffuse(m, light.intensity.rgb * factor, L, N);
    }
    outColor = vec4(I, 1.0);  // the UNORM target clamps to [0, 1]
}
