// capture --pixel X,Y (docs/cli.md, "Additions"; docs/shaders.md, "printf"): what the
// custom shaders' debugPrintfEXT calls print for that pixel, as
// "vkphong: printf (X,Y): TEXT" lines on stderr, from a pass of its own
// (render/pixel_printf.h) before the image is rendered the normal way.
#pragma once

#include "capture/render_options.h"

#include "render/frame.h"
#include "render/pixel_printf.h"
#include "render/renderer.h"
#include "scene/scene.h"

#include <optional>
#include <string>

namespace vkphong::capture {

// --pixel X,Y parsed and checked against the image size; none when not given. Throws
// UsageError for malformed text or a pixel outside the image.
std::optional<render::Pixel> pixelOption(const std::string& text, const RenderOptions& options);

// Whether the pass has anything to print: notes on stderr when the shaders call no
// debugPrintfEXT (nothing to do) or the vertex shader does (it prints for every vertex).
bool pixelPrintfWanted(const render::RendererConfig& config, const RenderOptions& options);

// The printf pass on its own instance and device, the scene's meshes still in `scene`;
// prints the lines (or a note that nothing was printed there). Returns the count of
// validation messages of the pass, which fail the run like the normal pass's when
// validation was asked for.
int printPixel(const RenderOptions& options, const scene::Scene& scene, const render::PreparedFrame& frame,
               const render::RendererConfig& config, render::Pixel pixel);

}  // namespace vkphong::capture
