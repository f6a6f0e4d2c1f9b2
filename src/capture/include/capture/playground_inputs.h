// The shader playground's inputs from the command line (docs/cli.md, "Shader playground"):
// the Params values (each member's default, then --uniform) and the --texture images,
// matched to what the compiled shaders declare, and handed to the renderer's user set.
#pragma once

#include "capture/render_options.h"

#include "glsl/user_inputs.h"
#include "glsl/user_values.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "scene/texture.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace vkphong::capture {

// One --texture: NAME=FILE.png, or NAME=FILE.png:srgb to decode it from sRGB.
struct TextureOption {
    std::string name;
    std::filesystem::path file;
    bool srgb = false;
};
// Throws UsageError naming the field for a malformed one.
TextureOption parseTextureOption(const std::string& text);

struct BoundTexture {
    uint32_t binding = 0;
    std::filesystem::path file;  // watched by the viewer
    scene::Texture image;
};

struct PlaygroundInputs {
    glsl::UserInputs user;  // as given, with ranges and defaults from the scene's parameters
    glsl::UserValues values;
    std::vector<BoundTexture> textures;
};

// For shaders that declare `user`: a member whose comment gives no range or default takes
// them from the scene parameter of its name (its min and max; a scalar its value). Throws
// UsageError for an unknown or malformed --uniform or --texture, and for a sampler no
// --texture binds ("sampler2D noise (a.frag:7) is bound by nothing: give --texture noise=FILE.png").
PlaygroundInputs playgroundInputs(const RenderOptions& options, const glsl::UserInputs& user,
                                  std::span<const scene::Parameter> parameters);

// What the renderer's user set starts with: the Params bytes and every image.
render::UserSetContents userSetContents(const PlaygroundInputs& inputs);

}  // namespace vkphong::capture
