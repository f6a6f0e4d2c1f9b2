// The Phong illumination model, one named function per term of the lecture's line
//     I = ke + ka La + sum over lights of kd Ld max(0, L.N)
// evaluated per RGB channel. N and L are unit vectors.
#ifndef VKPHONG_LIGHTING_GLSL
#define VKPHONG_LIGHTING_GLSL

vec3 emissive(GpuMaterial m) {
    return m.ke.rgb;
}

vec3 ambient(GpuMaterial m, vec3 La) {
    return m.ka.rgb * La;
}

vec3 diffuse(GpuMaterial m, vec3 Ld, vec3 L, vec3 N) {
    return m.kd.rgb * Ld * max(0.0, dot(L, N));
}

// The iterations: each mode adds the next term of the equation. SHADING_MODE and
// LIGHT_COUNT are specialization constants, so the branches and the loop are resolved
// when the pipeline is built.
vec3 illuminate(GpuMaterial m, vec3 N) {
    vec3 I = emissive(m);
    if (SHADING_MODE >= SHADING_AMBIENT) {
        I += ambient(m, frame.ambient.rgb);
    }
    if (SHADING_MODE >= SHADING_DIFFUSE) {
        for (uint i = 0u; i < LIGHT_COUNT; ++i) {
            GpuLight light = frame.lights[i];
            I += diffuse(m, light.intensity.rgb, light.toLight.xyz, N);
        }
    }
    return I;
}

#endif
