// Points and lines (PRIMITIVE, shared.h): no normal, so no light direction to weigh.
// They are lit as a surface facing every light at full strength would be without its
// specular term, I = ke + ka La + kd, each term shown in the modes and terms that show
// it on a triangle (docs/shaders.md, "Points and lines").
#ifndef VKPHONG_UNLIT_GLSL
#define VKPHONG_UNLIT_GLSL

vec3 unlitLight(GpuMaterial m) {
    vec3 I = vec3(0.0);
    if (shows(TERM_EMISSIVE)) I += m.ke.rgb;
    if (SHADING_MODE >= SHADING_AMBIENT && shows(TERM_AMBIENT)) I += m.ka.rgb * frame.ambient.rgb;
    if (SHADING_MODE >= SHADING_DIFFUSE && shows(TERM_DIFFUSE)) I += m.kd.rgb;
    return I;
}

#endif
