#include "png_file.h"

#include <stb_image_write.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <unistd.h>
#include <vector>

namespace vkphong::render {
namespace {

void append(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<uint8_t>*>(context);
    const auto* bytes = static_cast<const uint8_t*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

std::vector<uint8_t> encodePng(uint32_t width, uint32_t height, std::span<const uint8_t> rgba) {
    std::vector<uint8_t> png;
    const int w = static_cast<int>(width), h = static_cast<int>(height);
    if (!stbi_write_png_to_func(append, &png, w, h, 4, rgba.data(), w * 4))
        throw WriteError("cannot encode the PNG");
    return png;
}

void writeAll(const std::filesystem::path& path, std::span<const uint8_t> bytes) {
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (!file) throw WriteError(path.string() + ": cannot write: " + std::strerror(errno));
    const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
    const int writeErrno = errno;
    const bool closed = std::fclose(file) == 0;
    if (!written || !closed) {
        std::error_code ignored;
        std::filesystem::remove(path, ignored);
        throw WriteError(path.string() + ": cannot write: " + std::strerror(written ? errno : writeErrno));
    }
}

}  // namespace

void writePng(const std::filesystem::path& path, uint32_t width, uint32_t height,
              std::span<const uint8_t> rgba) {
    if (rgba.size() != size_t(width) * height * 4) throw std::invalid_argument("writePng: wrong pixel count");
    const std::vector<uint8_t> png = encodePng(width, height, rgba);
    std::filesystem::path temporary = path;
    temporary += ".tmp-" + std::to_string(::getpid());
    writeAll(temporary, png);
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    if (error) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw WriteError(path.string() + ": cannot write: " + error.message());
    }
}

}  // namespace vkphong::render
