#include "image/png_grey16.h"

#include "png_encode.h"
#include "png_memory_reader.h"
#include "image/png_read.h"
#include "image/png_text_read.h"

#include <png.h>

#include <stdexcept>

namespace vkphong::image {
namespace {

// libpng leaves by longjmp: this frame holds no C++ objects to unwind.
bool readGreyHeader(png_structp png, png_infop info, uint32_t& width, uint32_t& height) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_user_limits(png, kMaxImageSide, kMaxImageSide);
    static const png_byte kText[] = "tEXt\0zTXt\0iTXt";  // readPngText reads them, bounded
    png_set_keep_unknown_chunks(png, PNG_HANDLE_CHUNK_NEVER, kText, 3);
    png_read_info(png, info);
    width = png_get_image_width(png, info);
    height = png_get_image_height(png, info);
    return png_get_bit_depth(png, info) == 16 && png_get_color_type(png, info) == PNG_COLOR_TYPE_GRAY;
}

bool readGreyRows(png_structp png, png_infop info, png_bytepp rows) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    png_read_image(png, rows);
    png_read_end(png, info);
    return true;
}

void decodeGreyInto(png_structp png, png_infop info, Reader& reader, DecodedGrey16& image) {
    if (!readGreyHeader(png, info, image.width, image.height))
        throw PngReadError(reader.error[0] ? reader.error : "not a 16-bit grey PNG");
    std::vector<uint8_t> bytes(std::size_t(image.width) * image.height * 2);
    std::vector<png_bytep> rows(image.height);
    for (uint32_t y = 0; y < image.height; ++y) rows[y] = bytes.data() + std::size_t(y) * image.width * 2;
    if (!readGreyRows(png, info, rows.data())) throw PngReadError(reader.error);
    image.samples.resize(std::size_t(image.width) * image.height);
    for (std::size_t i = 0; i < image.samples.size(); ++i)
        image.samples[i] = uint16_t(bytes[2 * i] << 8 | bytes[2 * i + 1]);
}

}  // namespace

std::vector<uint8_t> encodeGrey16Png(uint32_t width, uint32_t height, std::span<const uint16_t> samples,
                                     std::span<const PngText> text) {
    if (samples.size() != std::size_t(width) * height)
        throw std::invalid_argument("encodeGrey16Png: wrong sample count");
    std::vector<uint8_t> bigEndian(samples.size() * 2);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        bigEndian[2 * i] = uint8_t(samples[i] >> 8);
        bigEndian[2 * i + 1] = uint8_t(samples[i] & 0xff);
    }
    return encodeRaw({width, height, PngLayout::Grey16, bigEndian.data()}, text);
}

DecodedGrey16 decodeGrey16Png(std::string_view bytes) {
    pngHeaderSize(bytes);  // a missing signature or an oversized image, in decodePng's words
    Reader reader{bytes.data(), bytes.size(), 0, ""};
    DecodedGrey16 image;
    withPngReader(reader, [&](png_structp png, png_infop info) { decodeGreyInto(png, info, reader, image); });
    image.text = readPngText(bytes).text;
    return image;
}

}  // namespace vkphong::image
