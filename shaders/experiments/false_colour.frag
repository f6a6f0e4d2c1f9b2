// A post pass (--post) that shows one lighting term in false colour: run it with
// --term, and each pixel's grey level (the term's value, clamped to [0, 1] by the UNORM
// image) becomes a colour on a blue - green - yellow - red ramp, so equal values show as
// bands of one colour and the falloff of, say, kd Ld max(0, L.N) is read at a glance.
//     vkphong capture robot_arm.json --term diffuse --post shaders/experiments/false_colour.frag -o out.png
#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

layout(set = SET_POST, binding = BINDING_POST_COLOR) uniform sampler2D postColor;
layout(set = SET_POST, binding = BINDING_POST_DEPTH) uniform sampler2D postDepth;

layout(location = 0) out vec4 outColor;

// 0 blue, 1/3 green, 2/3 yellow, 1 red.
vec3 ramp(float v) {
    const vec3 stops[4] = vec3[](vec3(0, 0, 1), vec3(0, 1, 0), vec3(1, 1, 0), vec3(1, 0, 0));
    float x = clamp(v, 0.0, 1.0) * 3.0;
    int i = min(int(x), 2);
    return mix(stops[i], stops[i + 1], x - float(i));
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec3 c = texelFetch(postColor, p, 0).rgb;
    float value = max(c.r, max(c.g, c.b));  // the brightest channel: the term at its strongest
    bool background = texelFetch(postDepth, p, 0).r == 1.0;
    outColor = vec4(background ? vec3(0.0) : ramp(value), 1.0);
}
