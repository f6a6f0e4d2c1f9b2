#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "lighting.glsl"

layout(location = LOCATION_POSITION) in vec3 inPosition;
layout(location = LOCATION_NORMAL) in vec3 inNormal;
layout(location = LOCATION_TEXCOORD) in vec2 inTexcoord;
layout(location = LOCATION_COLOR) in vec3 inColor;

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
// The material is the same for the whole draw: fetched once per vertex here rather than
// once per fragment (on a CPU rasteriser, per-fragment buffer loads dominate). Its kd
// (and ka, where ka follows kd) already carries this vertex's colour.
layout(location = 2) flat out GpuMaterial material;  // locations 2..5
// Gouraud: the equation evaluated here, per vertex, and interpolated across the face.
// Zero in the other interpolation modes (INTERPOLATION is a constant: no work).
layout(location = 6) out vec3 gouraudColor;
layout(location = 7) out vec2 texcoord;
// Gouraud: the part of gouraudColor that kd (and ka following it) contribute, which the
// fragment's texel modulates (phong.frag).
layout(location = 8) out vec3 gouraudTextured;

void main() {
    vec4 world = draw.model * vec4(inPosition, 1.0);
    worldPosition = world.xyz;
    // The normal matrix is the inverse transpose of the model matrix's 3x3 part,
    // computed on the CPU, so non-uniform and negative scales keep N perpendicular.
    worldNormal = draw.normalMatrix * inNormal;
    texcoord = inTexcoord;
    material = withColor(materials[draw.material], inColor);
    gouraudColor = vec3(0.0);
    gouraudTextured = vec3(0.0);
    if (INTERPOLATION == INTERPOLATION_GOURAUD) {
        vec3 N = normalize(worldNormal);
        vec3 V = viewVector(worldPosition);
        if (draw.twoSided != 0u) N = facingEye(N, V);
        // Clamped per vertex, as OpenGL's fixed-function lighting does before smoothing.
        gouraudColor = clamp(illuminate(material, worldPosition, N, V), 0.0, 1.0);
        gouraudTextured = clamp(illuminate(texturedPart(material), worldPosition, N, V), 0.0, 1.0);
    }
    gl_Position = frame.projection * frame.view * world;
}
