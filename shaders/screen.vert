// The playground's full-screen triangle (docs/shaders.md, "No scene" and "The post
// pass"): three vertices made from gl_VertexIndex, (-1,-1), (3,-1) and (-1,3), cover the
// viewport, so the fragment shader runs once per pixel with gl_FragCoord in pixels. No
// vertex inputs and no varyings.
#version 460

void main() {
    vec2 corner = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
