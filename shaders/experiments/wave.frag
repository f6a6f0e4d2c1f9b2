// A shader with no scene (glslViewer's and Shadertoy's 2D mode): run it alone and it is
// drawn over the whole image, gl_FragCoord in pixels from the top-left corner, with the
// clock. Rings move out from the centre at one per second.
//     vkphong view --frag shaders/experiments/wave.frag
//     vkphong capture --frag shaders/experiments/wave.frag --frames 0:47 --fps 24 -o wave_%02d.png
#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

layout(location = 0) out vec4 outColor;

void main() {
    vec2 p = (gl_FragCoord.xy - 0.5 * frame.resolution) / frame.resolution.y;  // centred, 1 = the height
    float rings = 0.5 + 0.5 * cos(40.0 * length(p) - 6.2831853 * frame.time);
    vec3 deep = vec3(0.05, 0.15, 0.35), crest = vec3(0.55, 0.85, 1.0);
    outColor = vec4(mix(deep, crest, rings), 1.0);
}
