// The pipeline cache's key for a renderer's shaders (gpu/pipeline_cache_file.h names the
// file by it): a 64-bit hash of the SPIR-V of every stage the renderer may build a
// pipeline from, so a renderer with other shaders (--vert, --frag, --post, another
// build's built-in ones) reads and writes another file.
#pragma once

#include "render/renderer.h"

#include <string>

namespace vkphong::render {

// 16 lowercase hex digits. The configured pair, the screen shader if any, and the built-in stages.
std::string shaderHash(const RendererConfig& config);

}  // namespace vkphong::render
