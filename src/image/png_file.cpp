#include "image/png_file.h"

#include "png_encode.h"

#include <png.h>

#include <vector>

namespace vkphong::image {
namespace {

void append(png_structp png, png_bytep data, png_size_t size) {
    auto* out = static_cast<std::vector<uint8_t>*>(png_get_io_ptr(png));
    out->insert(out->end(), data, data + size);
}

void flush(png_structp) {}

// libpng reports errors by longjmp, so this frame holds no C++ objects to unwind.
bool encodeRows(png_structp png, png_infop info, const RawImage& image, std::span<png_text> text) {
    if (setjmp(png_jmpbuf(png))) return false;
    if (!text.empty()) png_set_text(png, info, text.data(), static_cast<int>(text.size()));
    const bool grey = image.layout == PngLayout::Grey16;
    png_set_IHDR(png, info, image.width, image.height, grey ? 16 : 8, grey ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB_ALPHA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    // Rendered images are long flat spans: the "up" filter with light deflate is
    // ~15x faster than libpng's defaults (and stb's) for a file ~2x larger (bench/).
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
    png_set_compression_level(png, 3);
    png_write_info(png, info);
    const std::size_t rowBytes = std::size_t(image.width) * (grey ? 2 : 4);
    for (uint32_t y = 0; y < image.height; ++y) png_write_row(png, image.bytes + std::size_t(y) * rowBytes);
    png_write_end(png, info);
    return true;
}

// libpng's view of `text`, which must outlive it. Uncompressed: tEXt, as docs/cli.md says.
std::vector<png_text> pngTextChunks(std::span<const PngText> text) {
    std::vector<png_text> chunks(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i].key.empty() || text[i].key.size() > 79)
            throw std::invalid_argument("encodePng: a tEXt key must have 1 to 79 characters");
        chunks[i].compression = PNG_TEXT_COMPRESSION_NONE;
        chunks[i].key = const_cast<char*>(text[i].key.c_str());  // libpng only reads them
        chunks[i].text = const_cast<char*>(text[i].value.c_str());
        chunks[i].text_length = text[i].value.size();
    }
    return chunks;
}

}  // namespace

std::vector<uint8_t> encodeRaw(const RawImage& image, std::span<const PngText> text) {
    std::vector<png_text> chunks = pngTextChunks(text);
    std::vector<uint8_t> out;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) throw WriteError("cannot start the PNG encoder (out of memory)");
    png_set_write_fn(png, &out, append, flush);
    const bool encoded = encodeRows(png, info, image, chunks);
    png_destroy_write_struct(&png, &info);
    if (!encoded) throw WriteError("cannot encode the PNG");
    return out;
}

std::vector<uint8_t> encodePng(uint32_t width, uint32_t height, std::span<const uint8_t> rgba,
                               std::span<const PngText> text) {
    if (rgba.size() != size_t(width) * height * 4) throw std::invalid_argument("encodePng: wrong pixel count");
    return encodeRaw({width, height, PngLayout::Rgba8, rgba.data()}, text);
}

void writePng(const std::filesystem::path& path, uint32_t width, uint32_t height,
              std::span<const uint8_t> rgba) {
    io::OutputFile(path).write(encodePng(width, height, rgba));
}

}  // namespace vkphong::image
