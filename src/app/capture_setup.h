// What a capture prepares before any Vulkan object exists, shared by the single frame
// (capture.cpp) and the batch (batch_capture.cpp).
#pragma once

#include "capture.h"
#include "metadata.h"

#include "render/renderer.h"

namespace vkphong::app {

// The built-in shaders, with --vert/--frag compiled in their place where given; throws
// gpu::ShaderError with the compiler's messages.
render::ShaderCode captureShaders(const RenderOptions& options);

// The provenance of the metadata (none with --no-metadata). Read before the scene, so the
// hash is of the bytes the loader reads right after (unless the file changes in between).
CaptureProvenance captureProvenance(const CaptureOptions& options);

// A batch option without a batch (--frames, --sweep or --params): UsageError naming it.
void checkNotBatchOptions(const BatchOptions& batch);

}  // namespace vkphong::app
