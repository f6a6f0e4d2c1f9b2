#include "texture.h"

#include "io/input_file.h"

#include <stb_image.h>

#include <climits>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace vkphong::scene {

Texture decodeTexture(std::string_view bytes, std::string name) {
    if (bytes.size() > INT_MAX) throw std::runtime_error(name + ": images over 2 GiB are not supported");
    int w = 0, h = 0, channels = 0;
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    // The size first: stb_image would allocate whatever a header claims.
    if (!stbi_info_from_memory(data, int(bytes.size()), &w, &h, &channels)) {
        throw std::runtime_error(name + ": cannot decode the image (" + stbi_failure_reason() + ")");
    }
    if (w <= 0 || h <= 0 || std::uint32_t(w) > kMaxTextureSide || std::uint32_t(h) > kMaxTextureSide) {
        throw std::runtime_error(name + ": " + std::to_string(w) + "x" + std::to_string(h) + " texels; at most " +
                                 std::to_string(kMaxTextureSide) + " on a side are supported");
    }
    std::unique_ptr<stbi_uc, void (*)(void*)> texels(stbi_load_from_memory(data, int(bytes.size()), &w, &h, &channels, 4),
                                                     &stbi_image_free);
    if (!texels) throw std::runtime_error(name + ": cannot decode the image (" + stbi_failure_reason() + ")");
    Texture t;
    t.name = std::move(name);
    t.width = std::uint32_t(w);
    t.height = std::uint32_t(h);
    t.rgba.assign(texels.get(), texels.get() + std::size_t(w) * std::size_t(h) * 4);
    return t;
}

Texture loadTextureFile(const std::filesystem::path& path) {
    return decodeTexture(io::readInputFile(path), path.string());
}

}  // namespace vkphong::scene
