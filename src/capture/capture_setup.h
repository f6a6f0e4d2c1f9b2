// What a capture prepares before any Vulkan object exists, shared by the single frame
// (capture.cpp) and the batch (batch/batch_runner.cpp).
#pragma once

#include "capture/capture.h"
#include "capture/metadata.h"

#include "render/renderer.h"

#include <future>

namespace vkphong::capture {

// The built-in shaders, with --vert/--frag compiled in their place where given; throws
// glsl::ShaderError with the compiler's messages.
render::ShaderCode captureShaders(const RenderOptions& options);

// The renderer for the options: size, samples, the scene's shaders, the playground's
// full-screen shader (--post, or --frag with no scene) and what set 2 starts with (the
// Params defaults and --uniform, the --texture images). Throws as captureShaders does, and
// UsageError for a --uniform or --texture the shaders do not declare.
// `scene`: its parameters' ranges a Params member of the same name takes, its colour
// encoding unless --color overrides it (no scene file: linear).
render::RendererConfig captureRendererConfig(const RenderOptions& options, const scene::Scene& scene);

// The provenance of the metadata (none with --no-metadata), made while the scene loads:
// the hash of a large model takes a fraction of a second the other core is idle for.
// Streamed, so the file is not held twice; the file is checked first (here, on the
// calling thread), so a missing or irregular one is refused as before, by name.
std::future<CaptureProvenance> startCaptureProvenance(const CaptureOptions& options);

}  // namespace vkphong::capture
