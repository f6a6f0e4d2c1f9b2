// The lean built-in shader pairs (shaders/varyings.glsl, shaders/CMakeLists.txt): the
// built-in phong.vert and phong.frag compiled without the varyings phong.frag does not
// read for one interpolation mode, texturing and vertex colouring (and, for Phong and
// flat, without the flat material, which phong.frag then reads itself).
// lavapipe stores every declared vertex output of every vertex, so on a million vertices
// the full interface costs tens of MiB and a tenth of the draw; the image is the same.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace vkphong::render {

struct ShaderWords {
    std::span<const uint32_t> vertex, fragment;  // SPIR-V
};

// Whether `vertex` and `fragment` are both the built-in pair (builtinShaders()): only
// then may a lean pair replace them. A custom stage keeps the full interface of
// docs/shaders.md, and the built-in stage next to it stays the full one too.
bool isBuiltinPair(std::span<const uint32_t> vertex, std::span<const uint32_t> fragment);

// The lean pair for a pipeline: Gouraud interpolation or not (Phong and flat read the
// same varyings), with material maps or not, with vertex colours or not.
ShaderWords leanBuiltinPair(bool gouraud, bool textured, bool colored);

// The vertex-fed pair (render/vertex_fed.h): lit or Gouraud, without maps, with vertex
// colours or not; its fragment shader reads no push constant and no storage buffer.
ShaderWords vertexFedPair(bool gouraud, bool colored);

// The instruments' pairs (shaders/CMakeLists.txt): the lit textured coloured vertex shader
// with phong.frag writing draw index and eye depth; the full vertex shader with
// phong.frag recording one pixel's terms (render/instruments.h).
ShaderWords instrumentPair();
ShaderWords probePair();

// Every built-in stage a renderer may build a pipeline from besides its configured pair:
// the lean and vertex-fed pairs, the instruments' and shaders/screen.vert (the pipeline
// cache's key).
std::vector<std::span<const uint32_t>> builtinStages();

}  // namespace vkphong::render
