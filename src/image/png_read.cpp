#include "image/png_read.h"

#include "png_chunks.h"
#include "png_memory_reader.h"
#include "image/png_text_read.h"

#include "io/input_file.h"

#include <png.h>


namespace vkphong::image {

using image::kMaxImageSide;  // the one limit, shared with --width and --height

namespace {

// The header, and the conversions that make any PNG RGBA8.
bool readHeader(png_structp png, png_infop info, uint32_t& width, uint32_t& height) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_user_limits(png, kMaxImageSide, kMaxImageSide);
    // readPngText reads the text, bounded; libpng would inflate any zTXt up to 8 MB.
    static const png_byte kText[] = "tEXt\0zTXt\0iTXt";
    png_set_keep_unknown_chunks(png, PNG_HANDLE_CHUNK_NEVER, kText, 3);
    png_read_info(png, info);
    width = png_get_image_width(png, info);
    height = png_get_image_height(png, info);
    png_set_expand(png);  // palette to RGB, grey below 8 bits to 8, tRNS to alpha
    png_set_strip_16(png);
    png_set_gray_to_rgb(png);
    png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);  // no effect where there is alpha
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    return png_get_rowbytes(png, info) == std::size_t(width) * 4;
}

// The rows, then the chunks after the image data (tEXt may come there too).
bool readImage(png_structp png, png_infop info, png_bytepp rows) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_image(png, rows);
    png_read_end(png, info);
    return true;
}

void decodeInto(png_structp png, png_infop info, Reader& reader, DecodedPng& image) {
    if (!readHeader(png, info, image.width, image.height))
        throw PngReadError(reader.error[0] ? reader.error : "cannot convert it to 8-bit RGBA");
    image.rgba.resize(std::size_t(image.width) * image.height * 4);
    std::vector<png_bytep> rows(image.height);
    for (uint32_t y = 0; y < image.height; ++y) rows[y] = image.rgba.data() + std::size_t(y) * image.width * 4;
    if (!readImage(png, info, rows.data())) throw PngReadError(reader.error);
}

std::string sizeText(uint32_t width, uint32_t height) {
    return std::to_string(width).append(" x ").append(std::to_string(height));
}

// `body`'s PngReadError with `path: ` before its message.
template <typename F>
auto namingFile(const std::filesystem::path& path, F&& body) {
    try {
        return body();
    } catch (const PngReadError& e) {
        std::string message = path.string();
        throw PngReadError(message.append(": ").append(e.what()));
    }
}

}  // namespace

PngSize pngHeaderSize(std::string_view bytes) {
    if (!hasPngSignature(bytes)) throw PngReadError("not a PNG file (no PNG signature)");
    if (bytes.size() < 33 || bigEndian32(bytes, 8) != 13 || bytes.substr(12, 4) != "IHDR")
        throw PngReadError("a truncated or corrupt PNG (no IHDR header after the signature)");
    const PngSize size{bigEndian32(bytes, 16), bigEndian32(bytes, 20)};
    if (size.width > kMaxImageSide || size.height > kMaxImageSide)
        throw PngReadError(sizeText(size.width, size.height) + " pixels: over the " + std::to_string(kMaxImageSide) +
                           "-pixel limit of a side");
    return size;
}

DecodedPng decodePng(std::string_view bytes) {
    pngHeaderSize(bytes);  // our words for a missing signature or an oversized image
    Reader reader{bytes.data(), bytes.size(), 0, ""};
    DecodedPng image;
    withPngReader(reader, [&](png_structp png, png_infop info) { decodeInto(png, info, reader, image); });
    image.text = readPngText(bytes).text;
    return image;
}

PngFile openPng(const std::filesystem::path& path) {
    PngFile file{path, io::readInputFile(path), {}};
    file.size = namingFile(path, [&] { return pngHeaderSize(file.bytes); });
    return file;
}

DecodedPng decodePng(const PngFile& file) {
    return namingFile(file.path, [&] { return decodePng(std::string_view(file.bytes)); });
}

DecodedPng readPng(const std::filesystem::path& path) { return decodePng(openPng(path)); }

}  // namespace vkphong::image
