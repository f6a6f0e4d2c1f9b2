// Decoding images into the scene's plain Texture, within the texture budget: the textures
// of glTF images and OBJ map_Kd, and the images a shader samples (--texture).
#pragma once

#include "scene/limits.h"
#include "scene/texture.h"

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace vkphong::import {

// The most bytes one decoded texture may take (RGBA8, level 0), by default 256 MiB:
// a 1 MB PNG can claim 16384 x 16384 texels, 1 GiB decoded.
inline constexpr std::uint64_t kDefaultTextureBytes = std::uint64_t(256) << 20;

// A limit the image passes (its side, the budget, 2 GiB) or a malformed budget: a model
// with a missing or undecodable image draws without it, but one past a limit is refused
// (docs/limits.md).
struct TextureLimitError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The budget in force: VKPHONG_MAX_TEXTURE_BYTES (a positive integer) or the default. A
// malformed value is a std::runtime_error, not silently the default.
std::uint64_t textureByteLimit();

// Bytes that are no image stb_image reads (a truncated or mislabelled file): an importer
// may draw the model without the texture, where a limit below is always a refusal.
class UndecodableImage : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Decodes a PNG, JPEG, BMP, TGA or other image stb_image reads into RGBA8. Throws
// UndecodableImage "NAME: cannot decode the image (why)" for bytes it cannot decode, or, from the header before
// anything is decoded, an image over kMaxTextureSide or textureByteLimit():
// "NAME: 16384 x 16384 texels (1024.0 MiB decoded) are over the texture budget of 256.0 MiB (...)".
scene::Texture decodeTexture(std::string_view bytes, std::string name);

// Reads `path` with io::readInputFile and decodes it.
scene::Texture loadTextureFile(const std::filesystem::path& path);

}  // namespace vkphong::import
