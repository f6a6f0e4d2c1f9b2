#include "pixel_printf.h"

#include "capture/errors.h"

#include "gpu/device.h"
#include "gpu/instance.h"
#include "render/capture.h"

#include <charconv>
#include <cstdio>
#include <string_view>
#include <vector>

namespace vkphong::capture {
namespace {

bool parseCoordinate(std::string_view text, uint32_t& value) {
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc() && end == text.data() + text.size() && !text.empty();
}

void note(const std::string& text) {
    std::fprintf(stderr, "vkphong: note: %s\n", FieldText{Field::Pixel, ": " + text}.str().c_str());
}

std::string shaderName(const std::filesystem::path& file, const char* builtin) {
    return file.empty() ? std::string(builtin) : file.string();
}

}  // namespace

std::optional<render::Pixel> pixelOption(const std::string& text, const RenderOptions& options) {
    if (text.empty()) return std::nullopt;
    const std::size_t comma = text.find(',');
    render::Pixel pixel;
    if (comma == std::string::npos || !parseCoordinate(std::string_view(text).substr(0, comma), pixel.x) ||
        !parseCoordinate(std::string_view(text).substr(comma + 1), pixel.y))
        throw UsageError({Field::Pixel, " " + text + ": expected X,Y, two whole numbers (0,0 is the top left pixel)"});
    if (pixel.x >= options.width || pixel.y >= options.height)
        throw UsageError({Field::Pixel, " " + text + ": outside the " + std::to_string(options.width) + "x" +
                                            std::to_string(options.height) + " image (X 0.." +
                                            std::to_string(options.width - 1) + ", Y 0.." +
                                            std::to_string(options.height - 1) + ")"});
    return pixel;
}

bool pixelPrintfWanted(const render::RendererConfig& config, const RenderOptions& options) {
    const render::ShaderCode& shaders = config.shaders;
    const bool vertex = !config.noScene && render::callsDebugPrintf(shaders.vertex);
    // The scene's fragment shader, and the screen pass's (--post, or --frag with no scene).
    const bool fragment = (!config.noScene && render::callsDebugPrintf(shaders.fragment)) ||
                          (config.screenShader && render::callsDebugPrintf(*config.screenShader));
    if (vertex)
        note(shaderName(options.vert, "the vertex shader") +
             " calls debugPrintfEXT: it prints for every vertex drawn, not only for the pixel");
    if (!vertex && !fragment)
        note("neither " + shaderName(options.vert, "the built-in vertex shader") + " nor " +
             shaderName(options.frag, "the built-in fragment shader") + " calls debugPrintfEXT: nothing to print");
    return vertex || fragment;
}

int printPixel(const RenderOptions& options, const scene::Scene& scene, const render::PreparedFrame& frame,
               const render::RendererConfig& config, render::Pixel pixel) {
    std::vector<std::string> lines;
    gpu::InstanceOptions instanceOptions;
    instanceOptions.shaderPrintf = [&](std::string_view text) {
        for (std::string& line : render::printfLines(pixel, text)) lines.push_back(std::move(line));
    };
    gpu::Instance instance(instanceOptions);
    {
        gpu::Device device(instance, {options.device, {}});
        render::Renderer renderer(device, config);
        renderer.setScene(scene);
        render::Capture capture(device);
        render::renderPixel(capture, renderer, frame.draws, frame.uniforms, pixel);
    }  // every device object gone: the layer has said all it will
    for (const std::string& line : lines) std::fprintf(stderr, "%s\n", line.c_str());
    if (lines.empty())
        note(std::to_string(pixel.x) + "," + std::to_string(pixel.y) +
             ": nothing printed there (no fragment drawn at that pixel, or no debugPrintfEXT reached)");
    return instance.validationMessages();
}

}  // namespace vkphong::capture
