// debugPrintfEXT in the viewer (docs/shaders.md, "printf"): the pixel under the mouse is
// drawn again on a device of its own, made with the validation layer's printf, with the
// scissor on that pixel, and what the shaders printed there is shown in the panel. The
// window's own device never runs the layer's printf, which would instrument every frame.
// Made anew whenever what it draws changes (scene, shaders, size), so it holds no state
// to keep in step.
#pragma once

#include "gpu/device.h"
#include "gpu/instance.h"
#include "render/capture.h"
#include "render/pixel_printf.h"
#include "render/renderer.h"
#include "scene/scene.h"

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace vkphong::viewer {

class PixelPrinter {
public:
    PixelPrinter(const std::string& device, const render::RendererConfig& config, const scene::Scene& scene);

    // The lines the shaders printed at `pixel` for this frame: "vkphong: printf (X,Y): ...".
    std::vector<std::string> print(const scene::DrawList& draws, const shader::FrameUniforms& frame,
                                   std::span<const std::byte> params, render::Pixel pixel);

private:
    std::vector<std::string> lines_;  // filled by the instance's sink during print()
    render::Pixel pixel_;
    gpu::Instance instance_;
    gpu::Device device_;
    render::Renderer renderer_;
    render::Capture capture_;
};

// Whether any of the config's shaders calls debugPrintfEXT.
bool configPrints(const render::RendererConfig& config);

}  // namespace vkphong::viewer
