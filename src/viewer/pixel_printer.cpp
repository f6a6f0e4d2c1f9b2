#include "viewer/pixel_printer.h"

namespace vkphong::viewer {
namespace {

gpu::InstanceOptions printfInstance(std::vector<std::string>& lines, const render::Pixel& pixel) {
    gpu::InstanceOptions options;
    options.shaderPrintf = [&lines, &pixel](std::string_view text) {
        for (std::string& line : render::printfLines(pixel, text)) lines.push_back(std::move(line));
    };
    return options;
}

}  // namespace

bool configPrints(const render::RendererConfig& config) {
    const bool scene = !config.noScene &&
                       (render::callsDebugPrintf(config.shaders.vertex) || render::callsDebugPrintf(config.shaders.fragment));
    return scene || (config.screenShader && render::callsDebugPrintf(*config.screenShader));
}

PixelPrinter::PixelPrinter(const std::string& device, const render::RendererConfig& config, const scene::Scene& scene)
    : instance_(printfInstance(lines_, pixel_)),
      device_(instance_, {device, {}}),
      renderer_(device_, config),
      capture_(device_) {
    renderer_.setScene(scene);
}

std::vector<std::string> PixelPrinter::print(const scene::DrawList& draws, const shader::FrameUniforms& frame,
                                             std::span<const std::byte> params, render::Pixel pixel) {
    lines_.clear();
    pixel_ = pixel;
    renderer_.userSet().setParams(params);
    render::renderPixel(capture_, renderer_, draws, frame, pixel);
    return lines_;
}

}  // namespace vkphong::viewer
