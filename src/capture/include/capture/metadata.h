// The provenance a capture writes into its PNG as tEXt chunks (docs/cli.md, "Additions"):
// what made it (Software, the command line), from what (the scene's SHA-256, the
// parameter values used, the time, the shading) and on what (the device, the driver).
#pragma once

#include "capture/render_options.h"

#include "image/png_file.h"
#include "scene/scene.h"

#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace vkphong::capture {

// What the command knows before rendering; the device is asked at encoding time.
struct CaptureProvenance {
    std::string sceneSha256;               // of the scene file's bytes
    std::vector<std::string> commandLine;  // argv, argv[0] included
    float time = 0.0f;                     // --time: the animation clock
};

// Software, vkphong.scene-sha256, .parameters, .time, .shading, .device, .driver,
// .command, in that order.
// `parameters` with the values drawn.
std::vector<image::PngText> captureMetadata(const CaptureProvenance& provenance,
                                             const std::vector<scene::Parameter>& parameters,
                                             const render::ShadingOptions& shading, scene::ColorEncoding color,
                                             VkPhysicalDevice device);

// {"theta":60,"phi":30}: every parameter in file order, each float in its shortest
// round-trip form.
std::string parametersJson(const std::vector<scene::Parameter>& parameters);

// {"mode":"diffuse","interpolation":"phong","term":"all","color":"linear"}
std::string shadingJson(const render::ShadingOptions& shading, scene::ColorEncoding color);

// "llvmpipe, Mesa 22.3.6 (LLVM 15.0.6)": VkPhysicalDeviceDriverProperties' name and info.
std::string driverDescription(VkPhysicalDevice device);

// The words as a POSIX shell would take them back: plain words as they are, any other in
// single quotes (a quote inside as '\'').
std::string shellQuoted(const std::vector<std::string>& words);

}  // namespace vkphong::capture
