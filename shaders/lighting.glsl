// The Phong illumination model, one named function per term of the lecture's line
//     I = ke + ka La + sum over lights of att spot (kd Ld max(0, L.N) + specular)
//     specular = ks Ld max(0, R.V)^n   (phong; R = reflect(-L, N))
//              = ks Ld max(0, N.H)^n   (blinn; H = normalize(L + V))
// evaluated per RGB channel. N, L and V (towards the eye) are unit vectors; n is the
// material's shininess. tests/render/specular_test.cpp computes the same on the CPU.
#ifndef VKPHONG_LIGHTING_GLSL
#define VKPHONG_LIGHTING_GLSL

// The probe variant (-DPROBE=1, docs/instruments.md) records each term as it is added;
// in every other build the macro is nothing.
#if defined(PROBE) && PROBE
#define PROBE_RECORD(field, value) probe.field = vec4(value, 0.0)
#else
#define PROBE_RECORD(field, value)
#endif

vec3 emissive(GpuMaterial m) {
    return m.ke.rgb;
}

vec3 ambient(GpuMaterial m, vec3 La) {
    return m.ka.rgb * La;
}

vec3 diffuse(GpuMaterial m, vec3 Ld, vec3 L, vec3 N) {
    return m.kd.rgb * Ld * max(0.0, dot(L, N));
}

// max(0, c)^n with 0^n defined (GLSL leaves pow(0, n) undefined for n <= 0): 0 for
// n > 0, 1 for n == 0, the limit of c^0 as c -> 0.
float specularPower(float c, float n) {
    if (c > 0.0) return pow(c, n);
    return n == 0.0 ? 1.0 : 0.0;
}

// No specular from a light behind the surface (N.L <= 0): otherwise R.V or N.H can be
// positive there and light a highlight the diffuse term says is in shadow.
vec3 specularPhong(GpuMaterial m, vec3 Ld, vec3 L, vec3 N, vec3 V) {
    if (dot(N, L) <= 0.0) return vec3(0.0);
    vec3 R = reflect(-L, N);
    return m.ks.rgb * Ld * specularPower(dot(R, V), m.ks.a);
}

vec3 specularBlinn(GpuMaterial m, vec3 Ld, vec3 L, vec3 N, vec3 V) {
    vec3 LV = L + V;
    // L == -V cannot face the light and the eye at once: no highlight (and no NaN).
    if (dot(N, L) <= 0.0 || dot(LV, LV) == 0.0) return vec3(0.0);
    vec3 H = normalize(LV);
    return m.ks.rgb * Ld * specularPower(dot(N, H), m.ks.a);
}

// The material as a point of the surface sees it: kd scaled by a colour (a vertex
// colour, a texel), and ka too where it follows kd (ka.a == 1).
GpuMaterial scaledBy(GpuMaterial m, vec3 c) {
    m.kd.rgb *= c;
    if (m.ka.a == 1.0) m.ka.rgb *= c;
    return m;
}
GpuMaterial withColor(GpuMaterial m, vec3 vertexColor) { return scaledBy(m, vertexColor); }
GpuMaterial withTexel(GpuMaterial m, vec3 texel) { return scaledBy(m, texel); }

// The terms a texel scales: kd, and ka where it follows kd; ke and ks set to zero.
GpuMaterial texturedPart(GpuMaterial m) {
    m.ke.rgb = vec3(0.0);
    m.ks.rgb = vec3(0.0);
    if (m.ka.a != 1.0) m.ka.rgb = vec3(0.0);
    return m;
}

// A two-sided surface is lit on the side the eye sees: N turned towards V.
vec3 facingEye(vec3 N, vec3 V) {
    return dot(N, V) < 0.0 ? -N : N;
}

// Whether the image shows `term` (TERM, a specialization constant, picks one or all).
bool shows(uint term) {
    return TERM == TERM_ALL || TERM == term;
}

// Where a light is from the lit point P: the unit vector L towards it (out), and the
// factor att * spot its diffuse and specular terms are multiplied by, as OpenGL 2.1
// section 2.14.1 defines them with d = |position - P|:
//     att  = 1 / (k0 + k1 d + k2 d^2)
//     spot = max(0, -L.D)^exponent inside the cone, 0 outside, 1 with no cone.
// A directional light is L = toLight, factor 1.
float spotFactor(GpuLight light, vec3 L) {
    float cosCutoff = light.spot.w;
    if (cosCutoff < -1.0) return 1.0;  // no cone: cutoff 180, or not a spot
    float c = dot(-L, light.spot.xyz);
    if (c < cosCutoff) return 0.0;
    return specularPower(c, light.intensity.a);  // c >= 0 inside a cone of at most 90 degrees
}

float lightAt(GpuLight light, vec3 P, out vec3 L) {
    if (light.toLight.w == 0.0) {
        L = light.toLight.xyz;
        return 1.0;
    }
    vec3 toLight = light.toLight.xyz - P;
    float d = length(toLight);
    L = d > 0.0 ? toLight / d : vec3(0.0);  // at the light itself: no direction, no light
    vec3 k = light.attenuation.xyz;
    return spotFactor(light, L) / (k.x + k.y * d + k.z * d * d);
}

// V, the unit vector from P towards the eye; for an orthographic camera (eye.w == 0)
// the same everywhere: eye.xyz is then that direction.
vec3 viewVector(vec3 P) {
    return frame.eye.w == 0.0 ? frame.eye.xyz : normalize(frame.eye.xyz - P);
}

// The iterations: each mode adds the next term of the equation (phong and blinn both
// add a specular term to diffuse), each light's terms scaled by its att * spot.
// SHADING_MODE, TERM and LIGHT_COUNT are specialization constants, so the branches and
// the loop are resolved when the pipeline is built.
vec3 illuminate(GpuMaterial m, vec3 P, vec3 N, vec3 V) {
    vec3 I = vec3(0.0);
    if (shows(TERM_EMISSIVE)) {
        I += emissive(m);
        PROBE_RECORD(ke, emissive(m));
    }
    if (SHADING_MODE >= SHADING_AMBIENT && shows(TERM_AMBIENT)) {
        I += ambient(m, frame.ambient.rgb);
        PROBE_RECORD(ambient, ambient(m, frame.ambient.rgb));
    }
    if (SHADING_MODE >= SHADING_DIFFUSE) {
        for (uint i = 0u; i < LIGHT_COUNT; ++i) {
            GpuLight light = frame.lights[i];
            vec3 L;
            vec3 Ld = light.intensity.rgb * lightAt(light, P, L);
            if (shows(TERM_DIFFUSE)) {
                I += diffuse(m, Ld, L, N);
                PROBE_RECORD(diffuse[i], diffuse(m, Ld, L, N));
            }
            if (SHADING_MODE == SHADING_PHONG && shows(TERM_SPECULAR)) {
                I += specularPhong(m, Ld, L, N, V);
                PROBE_RECORD(specular[i], specularPhong(m, Ld, L, N, V));
            }
            if (SHADING_MODE == SHADING_BLINN && shows(TERM_SPECULAR)) {
                I += specularBlinn(m, Ld, L, N, V);
                PROBE_RECORD(specular[i], specularBlinn(m, Ld, L, N, V));
            }
        }
    }
    return I;
}

#endif
