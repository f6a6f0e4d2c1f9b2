// The material maps in the Phong model (docs/scene_format.md, "Material maps"), each a
// factor of one term of the equation
//     I = ke e + ka La o + sum over lights of att spot (kd Ld max(0, L.N') + ks Ld (R.V)^n)
// with e the emissive texel, o = 1 + strength (occlusion texel's r - 1), N' the normal
// map's N, and kd, ks, n from the metallic-roughness texel. MAPS, a specialization
// constant, says which the draw has: the others are never sampled.
#ifndef VKPHONG_MATERIAL_MAPS_GLSL
#define VKPHONG_MATERIAL_MAPS_GLSL

bool hasMap(uint bit) {
    return (MAPS & bit) != 0u;
}

// The Blinn-Phong exponent with the width of the Beckmann distribution for glTF's
// alpha = roughness^2 (import/gltf/gltf_material.cpp's shininessFor, at most 1000).
float shininessForRoughness(float roughness) {
    float alpha = roughness * roughness;
    if (alpha <= 0.0) return 1000.0;
    return clamp(2.0 / (alpha * alpha) - 2.0, 0.0, 1000.0);
}

#if defined(VERTEX_FED) && VERTEX_FED
// A vertex-fed draw (varyings.glsl) has no maps: every factor is neutral, and nothing
// here reads the MaterialMaps buffer or the push constants.
vec4 baseColorTexel(vec2 uv0, vec2 uv1) { return vec4(1.0); }
float occlusionFactor(vec2 uv0, vec2 uv1) { return 1.0; }
vec3 emissiveTexel(vec2 uv0, vec2 uv1) { return vec3(1.0); }
GpuMaterial withMetallicRoughness(GpuMaterial m, vec2 uv0, vec2 uv1) { return m; }
vec3 normalMapped(vec3 N, vec4 tangent, vec2 uv0, vec2 uv1) { return N; }
#else
// `map` sampled at the uv of its texCoord set through its KHR_texture_transform (the
// identity without one). The level of detail comes from the varyings' own derivatives
// carried through the transform's linear part, not from derivatives of the transformed
// uv: lavapipe's helper lanes (the 2x2 quad's pixels outside the triangle) read the
// MaterialMaps buffer as zeros, so along every triangle edge those would pick a wrong
// mip level, a line of wrong texels.
vec4 sampleMap(sampler2D image, GpuTextureMap map, vec2 uv0, vec2 uv1) {
    vec2 dx0 = dFdx(uv0), dy0 = dFdy(uv0), dx1 = dFdx(uv1), dy1 = dFdy(uv1);
    bool second = map.u.w == 1.0;
    vec3 uv = vec3(second ? uv1 : uv0, 1.0);
    mat2 linear = mat2(map.u.x, map.v.x, map.u.y, map.v.y);  // columns: d(uv')/du, d(uv')/dv
    return textureGrad(image, vec2(dot(map.u.xyz, uv), dot(map.v.xyz, uv)), linear * (second ? dx1 : dx0),
                       linear * (second ? dy1 : dy0));
}

// The base colour texel: rgb scales kd (and ka following it), a the alpha.
vec4 baseColorTexel(vec2 uv0, vec2 uv1) {
    if (!hasMap(MAP_BASE_COLOR)) return vec4(1.0);
    return sampleMap(baseColorTexture, materialMaps[draw.material].baseColor, uv0, uv1);
}

// glTF's occlusion rule: 1 + strength (r - 1), 1 where there is no map.
float occlusionFactor(vec2 uv0, vec2 uv1) {
    if (!hasMap(MAP_OCCLUSION)) return 1.0;
    GpuTextureMap map = materialMaps[draw.material].occlusion;
    return 1.0 + map.v.w * (sampleMap(occlusionTexture, map, uv0, uv1).r - 1.0);
}

vec3 emissiveTexel(vec2 uv0, vec2 uv1) {
    if (!hasMap(MAP_EMISSIVE)) return vec3(1.0);
    return sampleMap(emissiveTexture, materialMaps[draw.material].emissive, uv0, uv1).rgb;
}

// kd, ks and n per texel, by the formulas the importer uses for the factors alone
// (metallic m = factor * B, roughness r = factor * G): kd = base (1 - m / 2), ka = kd
// where it follows kd, ks = mix(0.04, base, m), n from r.
GpuMaterial withMetallicRoughness(GpuMaterial m, vec2 uv0, vec2 uv1) {
    if (!hasMap(MAP_METALLIC_ROUGHNESS)) return m;
    GpuMaterialMaps maps = materialMaps[draw.material];
    vec3 texel = sampleMap(metallicRoughnessTexture, maps.metallicRoughness, uv0, uv1).rgb;
    float metallic = maps.factors.x * texel.b, roughness = maps.factors.y * texel.g;
    m.kd.rgb = maps.base.rgb * (1.0 - 0.5 * metallic);
    if (m.ka.a == 1.0) m.ka.rgb = m.kd.rgb;
    m.ks.rgb = mix(vec3(0.04), maps.base.rgb, metallic);
    m.ks.a = shininessForRoughness(roughness);
    return m;
}

// N turned by the normal map: the texel's tangent-space normal (rgb * 2 - 1, xy times
// the map's scale) in the frame T, B = cross(N, T) w (glTF's rule), N. T is the vertex's
// tangent: the mesh's, or made from its UVs when it was uploaded (render/mesh_tangents.h);
// where it is 0 (no uv area) the map has no orientation and N stays.
vec3 normalMapped(vec3 N, vec4 tangent, vec2 uv0, vec2 uv1) {
    if (!hasMap(MAP_NORMAL) || dot(tangent.xyz, tangent.xyz) == 0.0) return N;
    GpuTextureMap map = materialMaps[draw.material].normal;
    vec3 t = sampleMap(normalTexture, map, uv0, uv1).rgb * 2.0 - 1.0;
    t.xy *= map.v.w;
    vec3 T = normalize(tangent.xyz - N * dot(N, tangent.xyz));
    vec3 B = cross(N, T) * (tangent.w < 0.0 ? -1.0 : 1.0);
    return normalize(T * t.x + B * t.y + N * t.z);
}

#endif  // VERTEX_FED

// The material a fragment sees, every map but the normal map applied: metallic-roughness,
// then the vertex colour and base texel (kd, ka following it), occlusion (ka), emissive (ke).
GpuMaterial mappedMaterial(GpuMaterial m, vec4 color, vec3 base, vec2 uv0, vec2 uv1) {
    m = withTexel(withColor(withMetallicRoughness(m, uv0, uv1), color.rgb), base);
    m.ka.rgb *= occlusionFactor(uv0, uv1);
    m.ke.rgb *= emissiveTexel(uv0, uv1);
    return m;
}

#endif
