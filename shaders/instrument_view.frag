// The viewer's instrument views (docs/instruments.md) over the instrument image (x: draw
// index + 1, 0 background; y: eye depth's float bits): the depth as grey (near white),
// each draw in its own colour, or the lit image left as it is (alpha 0); then the
// selected node's draws tinted and outlined, and the stepped draw outlined. Drawn with
// the full-screen triangle (screen.vert) and blended over a copy of the lit image.
// src/viewer/instrument_colors.cpp holds the same two formulas for the tests.
#version 460

layout(set = 0, binding = 0) uniform usampler2D ids;

layout(push_constant) uniform View {
    uint mode;            // 0: the lit image, 1: depth, 2: IDs
    uint outline;         // the outlined draw's index + 1, 0 none
    uint highlightFirst;  // the tinted draws' ids: [first, end)
    uint highlightEnd;
    float depthNear;      // eye depth shown white
    float depthFar;       // eye depth shown black
} view;

layout(location = 0) out vec4 color;

const vec3 kOutline = vec3(1.0, 0.85, 0.0);
const vec3 kTint = vec3(1.0, 0.45, 0.0);

// A fixed hash of the draw index (murmur3's finaliser), its three low bytes kept away
// from black: every frame gives a draw the same colour.
vec3 idColor(uint index) {
    uint h = (index + 1u) * 0x9E3779B1u;
    h ^= h >> 16;
    h *= 0x85EBCA6Bu;
    h ^= h >> 13;
    uvec3 bytes = uvec3(h & 255u, (h >> 8) & 255u, (h >> 16) & 255u);
    return vec3(55u + bytes % 201u) / 255.0;
}

// Linear in eye depth: near white, far black, clamped; 8-bit steps so the image holds
// exactly round(255 (1 - t)).
float depthGrey(float z) {
    float t = clamp((z - view.depthNear) / (view.depthFar - view.depthNear), 0.0, 1.0);
    return floor(255.0 * (1.0 - t) + 0.5) / 255.0;
}

uint idAt(ivec2 p) {
    return texelFetch(ids, clamp(p, ivec2(0), textureSize(ids, 0) - 1), 0).x;
}

bool highlighted(uint id) { return id >= view.highlightFirst && id < view.highlightEnd; }

// On the edge of a region: inside it, with a 4-neighbour outside.
bool edge(ivec2 p, uint id, bool tinted) {
    ivec2 n[4] = ivec2[](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1));
    for (int i = 0; i < 4; ++i) {
        uint other = idAt(p + n[i]);
        if (tinted ? !highlighted(other) : other != id) return true;
    }
    return false;
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    uvec2 texel = texelFetch(ids, p, 0).xy;
    uint id = texel.x;
    color = vec4(0.0);
    if (view.mode == 1u) color = vec4(vec3(id == 0u ? 0.0 : depthGrey(uintBitsToFloat(texel.y))), 1.0);
    if (view.mode == 2u) color = vec4(id == 0u ? vec3(0.0) : idColor(id - 1u), 1.0);
    if (highlighted(id)) {
        color = color.a > 0.0 ? vec4(mix(color.rgb, kTint, 0.4), 1.0) : vec4(kTint, 0.4);
        if (edge(p, id, true)) color = vec4(kTint, 1.0);
    }
    if (view.outline != 0u && id == view.outline && edge(p, id, false)) color = vec4(kOutline, 1.0);
}
