#include "capture/render_options.h"

#include "capture/errors.h"

namespace vkphong::capture {

render::ShadingMode shadingModeOption(const std::string& name) {
    if (auto mode = render::parseShadingMode(name)) return *mode;
    throw UsageError({Field::Shading, " " + name + ": unknown mode (modes: " + render::shadingModeList() + ")"});
}

render::Interpolation interpolationOption(const std::string& name) {
    if (auto interpolation = render::parseInterpolation(name)) return *interpolation;
    throw UsageError({Field::Interpolation, " " + name + ": unknown mode (modes: " + render::interpolationList() + ")"});
}

render::Term termOption(const std::string& name) {
    if (auto term = render::parseTerm(name)) return *term;
    throw UsageError({Field::Term, " " + name + ": unknown term (terms: " + render::termList() + ")"});
}

scene::ColorEncoding colorEncodingOption(const RenderOptions& options, const scene::Scene* scene) {
    if (options.color.empty()) return scene ? scene->color : scene::ColorEncoding::Linear;
    if (auto encoding = scene::parseColorEncoding(options.color)) return *encoding;
    throw UsageError({Field::Color, " " + options.color + ": unknown encoding (encodings: linear, srgb)"});
}

render::ShadingOptions shadingFromOptions(const RenderOptions& options) {
    return {shadingModeOption(options.shading), interpolationOption(options.interpolation), termOption(options.term)};
}

}  // namespace vkphong::capture
