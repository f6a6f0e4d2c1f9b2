// Normals as colour: N's components mapped from [-1, 1] to [0, 1]. +x is red, +y green,
// +z blue; a face whose colour jumps where the surface does not has a wrong normal.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

layout(location = 1) in vec3 worldNormal;

layout(location = 0) out vec4 outColor;

void main() {
    vec3 N = normalize(worldNormal);
    outColor = vec4(0.5 * N + 0.5, 1.0);
}
