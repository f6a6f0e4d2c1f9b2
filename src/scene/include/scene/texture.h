// Images a material samples (glTF baseColorTexture and the other maps, OBJ map_Kd) as
// plain CPU data: decoded RGBA8 texels and how they are sampled. The renderer uploads them,
// builds the mipmaps on the GPU and samples them (docs/scene_format.md, "Textures").
// Decoding is import's (import/image/texture.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vkphong::scene {

enum class Wrap { Repeat, ClampToEdge, MirroredRepeat };
enum class Filter { Nearest, Linear };

// glTF's sampler, in Vulkan's terms: minification within a level and between levels.
struct Sampler {
    Wrap wrapU = Wrap::Repeat, wrapV = Wrap::Repeat;
    Filter mag = Filter::Linear, min = Filter::Linear;
    bool mipmaps = true;                 // false: level 0 only (glTF NEAREST or LINEAR min filters)
    Filter betweenLevels = Filter::Linear;
    bool operator==(const Sampler&) const = default;
};

struct Texture {
    std::string name;  // the file or "FILE: images[N]", for messages and the panel
    std::uint32_t width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // width * height texels, top row first
    // Colour textures (base colour, emissive) are sRGB-encoded (glTF requires it; OBJ
    // files are painted images); data maps (normal, occlusion, metallic-roughness) are
    // not. Whether sampling decodes sRGB is the colour encoding's choice
    // (docs/scene_format.md, "Colour encoding"): only colour textures ever are.
    bool srgb = true;
    Sampler sampler;
};

}  // namespace vkphong::scene
