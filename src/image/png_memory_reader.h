// libpng reading from bytes in memory, shared by decodePng (RGBA8) and decodeGrey16Png:
// the read callback, the error and warning handlers, and the read struct's lifetime.
#pragma once

#include <png.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <new>

namespace vkphong::image {

// What libpng's callbacks see: the bytes left to read and the last error message. Plain
// data, since libpng leaves its frames by longjmp.
struct Reader {
    const char* data = nullptr;
    std::size_t size = 0, offset = 0;
    char error[256] = "";
};

inline void readBytes(png_structp png, png_bytep out, png_size_t length) {
    auto* reader = static_cast<Reader*>(png_get_io_ptr(png));
    if (reader->size - reader->offset < length) png_error(png, "the file ends early (truncated)");
    std::memcpy(out, reader->data + reader->offset, length);
    reader->offset += length;
}

[[noreturn]] inline void onError(png_structp png, png_const_charp message) {
    auto* reader = static_cast<Reader*>(png_get_error_ptr(png));
    std::snprintf(reader->error, sizeof reader->error, "%s", message);
    png_longjmp(png, 1);
}

inline void onWarning(png_structp, png_const_charp) {}  // a benign oddity is not the user's problem here

// `body(png, info)` with a read struct over `reader`'s bytes, destroyed however it leaves.
template <typename Body>
void withPngReader(Reader& reader, Body&& body) {
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &reader, onError, onWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        throw std::bad_alloc();
    }
    const auto release = [&](void*) { png_destroy_read_struct(&png, &info, nullptr); };
    const std::unique_ptr<void, decltype(release)> guard(&reader, release);
    png_set_read_fn(png, &reader, readBytes);
    body(png, info);
}

}  // namespace vkphong::image
