#include "image/png_read.h"

#include "png_chunks.h"
#include "image/png_text_read.h"

#include "io/input_file.h"

#include <png.h>

#include <cstring>
#include <memory>

namespace vkphong::image {

using image::kMaxImageSide;  // the one limit, shared with --width and --height

namespace {

// What libpng's callbacks see: the bytes left to read and the last error message. Plain
// data, since libpng leaves its frames by longjmp.
struct Reader {
    const char* data = nullptr;
    std::size_t size = 0, offset = 0;
    char error[256] = "";
};

void readBytes(png_structp png, png_bytep out, png_size_t length) {
    auto* reader = static_cast<Reader*>(png_get_io_ptr(png));
    if (reader->size - reader->offset < length) png_error(png, "the file ends early (truncated)");
    std::memcpy(out, reader->data + reader->offset, length);
    reader->offset += length;
}

[[noreturn]] void onError(png_structp png, png_const_charp message) {
    auto* reader = static_cast<Reader*>(png_get_error_ptr(png));
    std::snprintf(reader->error, sizeof reader->error, "%s", message);
    png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}  // a benign oddity is not the user's problem here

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
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &reader, onError, onWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        throw std::bad_alloc();
    }
    // Destroyed however decodeInto leaves.
    const auto release = [&](void*) { png_destroy_read_struct(&png, &info, nullptr); };
    const std::unique_ptr<void, decltype(release)> guard(&reader, release);
    png_set_read_fn(png, &reader, readBytes);
    DecodedPng image;
    decodeInto(png, info, reader, image);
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
