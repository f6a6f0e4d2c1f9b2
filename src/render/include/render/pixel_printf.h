// Shader printf for one pixel (debugPrintfEXT, GL_EXT_debug_printf; docs/shaders.md,
// "printf"). The validation layer's debug printf prints for every invocation that calls
// it, so the frame is drawn a second time with the scissor on the chosen pixel: only
// that pixel's fragment invocations run. That pass is on a device of a
// gpu::Instance made with InstanceOptions::shaderPrintf, which routes the layer's
// messages to a sink; the image itself comes from the normal pass, so printf never
// changes a pixel. The vertex shader still runs for every vertex.
#pragma once

#include "render/capture.h"
#include "render/renderer.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace vkphong::render {

// A pixel of the image: 0,0 the top left, as gl_FragCoord counts (its centre X+0.5, Y+0.5).
struct Pixel {
    uint32_t x = 0, y = 0;
};

// Whether the SPIR-V imports NonSemantic.DebugPrintf, which glslang emits exactly when
// the shader calls debugPrintfEXT.
bool callsDebugPrintf(std::span<const uint32_t> spirv);

// The frame drawn with the scissor on `pixel` only, submitted and waited for (the layer
// hands the printf output to the instance's sink by then); the scissor is reset after.
void renderPixel(Capture& capture, Renderer& renderer, const scene::DrawList& draws,
                 const shader::FrameUniforms& frame, Pixel pixel);

// "vkphong: printf (X,Y): TEXT", one line per line of `text` (a trailing newline, as in
// debugPrintfEXT("v=%f\n", v), adds none).
std::vector<std::string> printfLines(Pixel pixel, std::string_view text);

}  // namespace vkphong::render
