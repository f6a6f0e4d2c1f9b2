// Which of the varyings phong.vert writes and phong.frag reads. All of them unless the
// build says otherwise: the files as shipped (and as compiled from source at run time)
// have the full interface of docs/shaders.md. shaders/CMakeLists.txt also compiles lean
// pairs, each without the varyings the fragment shader does not read for one
// interpolation mode, texturing and vertex colouring, because lavapipe stores every
// declared output of every vertex (for a million vertices, tens of MiB and a tenth of
// the draw).
#ifndef VKPHONG_VARYINGS_GLSL
#define VKPHONG_VARYINGS_GLSL

#ifndef VARY_LIT          // worldPosition, worldNormal, material: lit per fragment
#define VARY_LIT 1
#endif
#ifndef VARY_GOURAUD      // gouraudColor (and gouraudTextured if VARY_TEXCOORD)
#define VARY_GOURAUD 1
#endif
#ifndef VARY_TEXCOORD     // texcoord, texcoord1 (and with VARY_LIT the tangent): the maps
#define VARY_TEXCOORD 1
#endif
#ifndef VARY_COLOR        // vertexColor, interpolated: a mesh with vertex colours
#define VARY_COLOR 1
#endif
// With VARY_LIT: the flat material (locations 2..5) if 1; if 0, the fragment shader
// reads the material from the buffer itself: no flat input where the material takes four.
#ifndef VARY_MATERIAL
#define VARY_MATERIAL 1
#endif
// 1: the fragment shader reads no push constant and no storage buffer; what it needs of
// the draw comes from the vertex shader (the flat material, drawTwoSided), so the host can
// push to the vertex stage alone (render/vertex_fed.h: on lavapipe a fragment push, or a
// storage buffer the fragment stage may read, rebuilds 33 KB of fragment state per draw).
// Only for draws without maps and opaque: those read the MaterialMaps buffer.
#ifndef VERTEX_FED
#define VERTEX_FED 0
#endif
#if VERTEX_FED && VARY_LIT && !VARY_MATERIAL
#error "VERTEX_FED needs the flat material (VARY_MATERIAL 1)"
#endif
#if VERTEX_FED && VARY_TEXCOORD
#error "VERTEX_FED draws have no maps (VARY_TEXCOORD 0)"
#endif

#endif
