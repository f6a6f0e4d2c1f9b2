#version 460
#extension GL_GOOGLE_include_directive : require
#if defined(VERTEX_FED) && VERTEX_FED
#define VKPHONG_NO_DRAW_DATA 1  // shared.h: no push constants, no material buffers
#endif
#include "shared.h"
#include "lighting.glsl"
#include "unlit.glsl"
#include "material_maps.glsl"
#include "varyings.glsl"

#if VARY_LIT
layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
#if VARY_MATERIAL
layout(location = 2) flat in GpuMaterial material;
#endif
#endif
#if VARY_GOURAUD
layout(location = 6) in vec3 gouraudColor;
#endif
#if VARY_TEXCOORD
layout(location = 7) in vec2 texcoord;
layout(location = 10) in vec2 texcoord1;
#endif
#if VARY_GOURAUD && VARY_TEXCOORD
layout(location = 8) in vec3 gouraudTextured;
#endif
#if VARY_COLOR
layout(location = 9) in vec4 vertexColor;
#endif
#if VARY_LIT && VARY_TEXCOORD
layout(location = 11) in vec4 worldTangent;
#endif
#if VARY_LIT && VERTEX_FED
layout(location = 12) flat in uint drawTwoSided;  // draw.twoSided, from the vertex shader
#endif

// The instrument pass (-DINSTRUMENTS=1) and the probe (-DPROBE=1) write the draw's index
// + 1 and the eye-space depth z along the view axis (its float bits) instead of a colour
// (docs/instruments.md); the probe also records the pixel's terms (GpuProbe).
#if !defined(INSTRUMENTS)
#define INSTRUMENTS 0
#endif
#if !defined(PROBE)
#define PROBE 0
#endif
#if INSTRUMENTS || PROBE
layout(location = 0) out uvec2 outInstrument;
#else
layout(location = 0) out vec4 outColor;
#endif

// What the fragment's maps are sampled with and scaled by.
struct Surface {
    vec2 uv0, uv1;
    vec4 color;  // the interpolated vertex colour
    vec4 base;   // the base colour texel
};

// Lit per vertex (phong.vert); the texel scales the kd part, which the vertex computed
// with a white texel: exact while no vertex value was clamped. The emissive and
// occlusion maps scale their terms here; normal and metallic-roughness maps, which
// change N, ks and n, need the equation per fragment.
vec3 gouraudLight(Surface s) {
#if VARY_GOURAUD
    vec3 I = gouraudColor;
#if VARY_TEXCOORD
    I += gouraudTextured * (s.base.rgb - 1.0);  // untextured: base - 1.0 is zero
#endif
#if !VERTEX_FED
    if (hasMap(MAP_EMISSIVE | MAP_OCCLUSION)) {
        GpuMaterial m = withTexel(withColor(materials[draw.material], s.color.rgb), s.base.rgb);
        if (shows(TERM_EMISSIVE)) I += emissive(m) * (emissiveTexel(s.uv0, s.uv1) - 1.0);
        if (SHADING_MODE >= SHADING_AMBIENT && shows(TERM_AMBIENT))
            I += ambient(m, frame.ambient.rgb) * (occlusionFactor(s.uv0, s.uv1) - 1.0);
    }
#endif
    return I;
#else
    return vec3(0.0);  // a lean variant for the other modes: never reached
#endif
}

vec3 fragmentLight(Surface s) {
#if VARY_LIT
    vec3 V = viewVector(worldPosition);
    vec3 N = normalize(worldNormal);
    if (INTERPOLATION == INTERPOLATION_FLAT) {
        // The face's own normal: the screen-space derivatives of the position span
        // the triangle's plane. Turned to the side the vertex normals face.
        vec3 face = normalize(cross(dFdx(worldPosition), dFdy(worldPosition)));
        N = dot(face, N) < 0.0 ? -face : face;
    }
#if VERTEX_FED
    if (drawTwoSided != 0u) N = facingEye(N, V);
#else
    if (draw.twoSided != 0u) N = facingEye(N, V);
#endif
#if VARY_TEXCOORD
    N = normalMapped(N, worldTangent, s.uv0, s.uv1);
#endif
    PROBE_RECORD(position, worldPosition);
    PROBE_RECORD(normal, N);
#if !VARY_MATERIAL
    GpuMaterial material = materials[draw.material];
#endif
    GpuMaterial m = mappedMaterial(material, s.color, s.base.rgb, s.uv0, s.uv1);
    if (PRIMITIVE != PRIMITIVE_TRIANGLES) return unlitLight(m);
    return illuminate(m, worldPosition, N, V);
#else
    return vec3(0.0);  // a lean Gouraud variant: never reached
#endif
}

#if INSTRUMENTS || PROBE
// z along the view axis in eye space (positive in front of the eye), for perspective and
// orthographic cameras alike.
float eyeDepth() {
    return -(frame.view * vec4(worldPosition, 1.0)).z;
}
#endif

#if PROBE
// The probe draws only the draw the instrument pass found at the pixel (scissored to it);
// of that draw's fragments there, the one at the depth found is the visible one.
bool probed() {
    return draw.drawIndex + 1u == probe.target.x && floatBitsToUint(eyeDepth()) == probe.target.y;
}

void probeRecord(Surface s) {
    vec3 I = fragmentLight(s);
    probe.sum = vec4(I, 0.0);
    probe.target.z = 1u;
}
#endif

Surface surface() {
    Surface s;
#if VARY_TEXCOORD
    s.uv0 = texcoord;
    s.uv1 = texcoord1;
#else
    s.uv0 = s.uv1 = vec2(0.0);
#endif
#if VARY_COLOR
    s.color = vertexColor;
#else
    s.color = vec4(1.0);  // a lean variant: the mesh has no vertex colours
#endif
    // MAPS is a constant: a pipeline without maps does not sample at all.
    s.base = baseColorTexel(s.uv0, s.uv1);
    return s;
}

void main() {
    Surface s = surface();
    // Alpha: the material's times the texel's times the vertex's; Opaque ignores it.
    float alpha = 1.0;
#if !VERTEX_FED  // opaque: the alpha is not read
    if (ALPHA_MODE != ALPHA_OPAQUE) alpha = materialMaps[draw.material].base.a * s.base.a * s.color.a;
    if (ALPHA_MODE == ALPHA_MASK && alpha < materialMaps[draw.material].factors.z) discard;
#endif
#if INSTRUMENTS || PROBE
    // A blended fragment of alpha 0 leaves the image as it was: it covers nothing.
    if (ALPHA_MODE == ALPHA_BLEND && alpha <= 0.0) discard;
    outInstrument = uvec2(draw.drawIndex + 1u, floatBitsToUint(eyeDepth()));
#endif
#if PROBE
    if (!probed()) discard;  // another fragment of the draw: leave the pixel as found
    probeRecord(s);
#elif INSTRUMENTS
    return;
#else
    vec3 I = INTERPOLATION == INTERPOLATION_GOURAUD ? gouraudLight(s) : fragmentLight(s);
    // The UNORM target clamps to [0, 1]. Blend: the pipeline mixes by alpha and keeps the
    // image's alpha 1.
    outColor = vec4(I, ALPHA_MODE == ALPHA_BLEND ? alpha : 1.0);
#endif
}
