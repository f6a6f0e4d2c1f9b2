// A post pass (--post): black outlines where the depth jumps, drawn over the lit image.
// Each pixel's window depth is taken back to eye space through the frame's projection
// (perspective or orthographic alike), so the test is on distances, not on window depth,
// which crowds towards 1 far away. A pixel is an edge when one of its four neighbours
// is more than 5% nearer or farther: both sides of a jump, a line two pixels wide.
//     vkphong capture robot_arm.json --post shaders/experiments/outline.frag -o out.png
#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

layout(set = SET_POST, binding = BINDING_POST_COLOR) uniform sampler2D postColor;
layout(set = SET_POST, binding = BINDING_POST_DEPTH) uniform sampler2D postDepth;

layout(location = 0) out vec4 outColor;

// The eye-space distance along the view axis of pixel p's depth (background: the far plane).
float eyeDistance(ivec2 p) {
    vec2 ndc = (vec2(p) + 0.5) / frame.resolution * 2.0 - 1.0;
    vec4 eye = inverse(frame.projection) * vec4(ndc, texelFetch(postDepth, p, 0).r, 1.0);
    return -eye.z / eye.w;
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 last = ivec2(frame.resolution) - 1;
    float z = eyeDistance(p);
    bool edge = false;
    const ivec2 neighbours[4] = ivec2[](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1));
    for (int i = 0; i < 4; ++i) {
        float n = eyeDistance(clamp(p + neighbours[i], ivec2(0), last));
        edge = edge || abs(n - z) > 0.05 * min(n, z);
    }
    outColor = edge ? vec4(0.0, 0.0, 0.0, 1.0) : vec4(texelFetch(postColor, p, 0).rgb, 1.0);
}
