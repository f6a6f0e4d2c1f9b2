#include "texture/image_header.h"

namespace vkphong::import {
namespace {

std::uint32_t bigEndian(std::string_view bytes, std::size_t at, std::size_t n) {
    std::uint32_t value = 0;
    for (std::size_t i = 0; i < n; ++i) value = value << 8 | static_cast<unsigned char>(bytes[at + i]);
    return value;
}

std::optional<ImageSize> pngSize(std::string_view bytes) {
    if (bytes.size() < 24 || bytes.substr(12, 4) != "IHDR") return std::nullopt;
    return ImageSize{bigEndian(bytes, 16, 4), bigEndian(bytes, 20, 4)};
}

// Start-of-frame markers: C0-CF but C4 (DHT), C8 (JPG) and CC (DAC).
bool isFrameMarker(unsigned char m) { return m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC; }

std::optional<ImageSize> jpegSize(std::string_view bytes) {
    for (std::size_t at = 2; at + 4 <= bytes.size();) {
        if (static_cast<unsigned char>(bytes[at]) != 0xFF) return std::nullopt;
        const auto marker = static_cast<unsigned char>(bytes[at + 1]);
        if (marker == 0xFF) {  // fill byte
            ++at;
            continue;
        }
        const std::size_t length = bigEndian(bytes, at + 2, 2);
        if (isFrameMarker(marker)) {
            if (at + 9 > bytes.size()) return std::nullopt;
            return ImageSize{bigEndian(bytes, at + 7, 2), bigEndian(bytes, at + 5, 2)};  // height first
        }
        if (length < 2) return std::nullopt;
        at += 2 + length;
    }
    return std::nullopt;
}

}  // namespace

std::optional<ImageSize> pngOrJpegSize(std::string_view bytes) {
    if (bytes.starts_with("\x89PNG\r\n\x1a\n")) return pngSize(bytes);
    if (bytes.starts_with("\xFF\xD8")) return jpegSize(bytes);
    return std::nullopt;
}

}  // namespace vkphong::import
