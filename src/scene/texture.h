// Images that modulate a material's kd (glTF baseColorTexture, OBJ map_Kd) as plain
// CPU data: decoded RGBA8 texels and how they are sampled. The renderer uploads them,
// builds the mipmaps on the GPU and samples them (docs/scene_format.md, "Textures").
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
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
    // Colour textures are sRGB-encoded (glTF requires it of baseColorTexture; OBJ files
    // are painted images): sampled as sRGB, so lighting sees linear values.
    bool srgb = true;
    Sampler sampler;
};

// The most texels along either side (Vulkan guarantees 4096; lavapipe offers 16384).
inline constexpr std::uint32_t kMaxTextureSide = 16384;

// The most bytes one decoded texture may take (RGBA8, level 0), by default 256 MiB:
// a 1 MB PNG can claim 16384 x 16384 texels, 1 GiB decoded.
inline constexpr std::uint64_t kDefaultTextureBytes = std::uint64_t(256) << 20;

// The budget in force: VKPHONG_MAX_TEXTURE_BYTES (a positive integer) or the default. A
// malformed value is a std::runtime_error, not silently the default.
std::uint64_t textureByteLimit();

// Decodes a PNG, JPEG, BMP, TGA or other image stb_image reads into RGBA8. Throws
// std::runtime_error "NAME: what" for bytes it cannot decode, or, from the header before
// anything is decoded, an image over kMaxTextureSide or textureByteLimit():
// "NAME: 16384 x 16384 texels (1024.0 MiB decoded) are over the texture budget of 256.0 MiB (...)".
Texture decodeTexture(std::string_view bytes, std::string name);

// Reads `path` with io::readInputFile and decodes it.
Texture loadTextureFile(const std::filesystem::path& path);

}  // namespace vkphong::scene
