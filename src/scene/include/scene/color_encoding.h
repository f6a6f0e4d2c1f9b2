// The colour encoding a scene is rendered with (docs/scene_format.md, "Colour encoding"):
// linear keeps OpenGL's and the lecture's semantics (textures sampled as stored, the PNG
// holds I as computed); srgb follows glTF (colour textures decoded, lighting linear, the
// result sRGB-encoded in the PNG and on screen).
#pragma once

#include <optional>
#include <string_view>

namespace vkphong::scene {

enum class ColorEncoding { Linear, Srgb };

inline const char* colorEncodingName(ColorEncoding e) { return e == ColorEncoding::Srgb ? "srgb" : "linear"; }

inline std::optional<ColorEncoding> parseColorEncoding(std::string_view name) {
    if (name == "linear") return ColorEncoding::Linear;
    if (name == "srgb") return ColorEncoding::Srgb;
    return std::nullopt;
}

}  // namespace vkphong::scene
