#include "import/texture.h"

#include "texture/image_header.h"

#include "io/byte_limit.h"
#include "io/input_file.h"

#include <stb_image.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace vkphong::import {
namespace {

using io::bytesText;

[[noreturn]] void cannotDecode(const std::string& name) {
    const char* reason = stbi_failure_reason();
    throw UndecodableImage(name + ": cannot decode the image" + (reason && *reason ? " (" + std::string(reason) + ")" : ""));
}

// The size from the header, PNG and JPEG read here (stb_image's probe fails on those
// too large for it: "unknown image type"), the rest by stb_image.
ImageSize sizeOf(std::string_view bytes, const std::string& name) {
    if (const std::optional<ImageSize> size = pngOrJpegSize(bytes)) return *size;
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), int(bytes.size()), &w, &h, &channels)) {
        cannotDecode(name);
    }
    return {std::uint32_t(w), std::uint32_t(h)};
}

// Refuses, before a byte is decoded, a size stb_image would allocate for whatever it is.
void checkSize(const ImageSize& size, const std::string& name) {
    const std::string texels = std::to_string(size.width) + " x " + std::to_string(size.height) + " texels";
    if (size.width == 0 || size.height == 0) throw UndecodableImage(name + ": the image header gives " + texels);
    if (size.width > scene::kMaxTextureSide || size.height > scene::kMaxTextureSide) {
        throw TextureLimitError(name + ": " + texels + " exceed the limit of " + std::to_string(scene::kMaxTextureSide) +
                                 " on a side");
    }
    const std::uint64_t bytes = std::uint64_t(size.width) * size.height * 4, limit = textureByteLimit();
    if (bytes > limit) {
        throw TextureLimitError(name + ": " + texels + " (" + bytesText(bytes) + " decoded) are over the texture budget of " +
                                 bytesText(limit) + " (set VKPHONG_MAX_TEXTURE_BYTES to raise it)");
    }
}

}  // namespace

std::uint64_t textureByteLimit() {
    return io::byteLimitFromEnvironment("VKPHONG_MAX_TEXTURE_BYTES", kDefaultTextureBytes, [](const std::string& text) {
        throw TextureLimitError("VKPHONG_MAX_TEXTURE_BYTES: expected a positive integer (bytes), got " + text.substr(0, 80));
    });
}

scene::Texture decodeTexture(std::string_view bytes, std::string name) {
    if (bytes.size() > INT_MAX) throw TextureLimitError(name + ": images over 2 GiB are not supported");
    checkSize(sizeOf(bytes, name), name);
    int w = 0, h = 0, channels = 0;
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    std::unique_ptr<stbi_uc, void (*)(void*)> texels(stbi_load_from_memory(data, int(bytes.size()), &w, &h, &channels, 4),
                                                     &stbi_image_free);
    if (!texels) cannotDecode(name);
    checkSize({std::uint32_t(w), std::uint32_t(h)}, name);  // as decoded, whatever the header said
    scene::Texture t;
    t.name = std::move(name);
    t.width = std::uint32_t(w);
    t.height = std::uint32_t(h);
    t.rgba.assign(texels.get(), texels.get() + std::size_t(w) * std::size_t(h) * 4);
    return t;
}

scene::Texture loadTextureFile(const std::filesystem::path& path) {
    return decodeTexture(io::readInputFile(path), path.string());
}

}  // namespace vkphong::import
